"""Unit conversions used across the layers (one definition each)."""

NS_PER_S = 1_000_000_000  # nanoseconds in a second: sim and wall times in messages and bags are integer ns
