"""Command-line values outside their range are refused by the option's name and the allowed range,
in one line with exit code 2 (argparse's usage error), before anything runs."""

from __future__ import annotations

import pytest

from skijump import cli


@pytest.mark.parametrize(
    ("argv", "message"),
    [
        (["bench", "run", "--pairs", "0"], "argument --pairs: 0 is out of range; it must be in [1, 20]"),
        (["bench", "run", "--pairs", "21"], "argument --pairs: 21 is out of range; it must be in [1, 20]"),
        (["bench", "run", "--pairs", "two"], "argument --pairs: 'two' is not an integer"),
        (["bench", "run", "--domain-id", "233"], "argument --domain-id: 233 is out of range; ROS_DOMAIN_ID must be in [0, 232]"),
    ],
)
def test_an_out_of_range_option_is_refused_by_name(argv, message, capsys):
    with pytest.raises(SystemExit) as exit_info:
        cli.main(argv)
    assert exit_info.value.code == 2
    err = capsys.readouterr().err.strip().splitlines()
    assert err[-1].endswith(f"error: {message}"), err
