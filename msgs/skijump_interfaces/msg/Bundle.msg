# What one participant published since its previous bundle: the topic of each message and its
# CDR bytes, the very bytes published on that topic (run id and tag included). A participant sends
# one with each acknowledgement, on its stage's topic /bundle/<node kind>, for the readers that take
# its streams in bundles (skijump.record.steptable.in_bundles: the recorder, the carrier's readers):
# they take one message per acknowledgement instead of one per output and step.
string[] topics                      # the topic of each message, in publication order
uint32[] sizes                       # the size of each message's CDR bytes, in the same order
uint8[] data                         # the messages' CDR bytes, one after another
