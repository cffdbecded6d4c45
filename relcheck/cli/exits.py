"""Exit codes of the command line (README: 0 holds/certified, 1 violated, 3 unknown,
2 bad input or usage, 4 internal error, 130 interrupted)."""

EXIT = {"holds": 0, "certified": 0, "violated": 1, "unknown": 3}
