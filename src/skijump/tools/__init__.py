"""Command-line tools: launcher, benchmarks, plots (everything behind ./skijump)."""
