"""Reading `gazelab test`'s table, for the tests that run a scenario with and without a part."""

import re


def verdicts(stdout, scenario):
    """(figure, bound) -> verdict ("pass" or "FAIL"), from `gazelab test`'s table."""
    out = {}
    for line in stdout.splitlines():
        m = re.match(re.escape(scenario) + r"\s+(\S+)\s+(.+?)\s+(\S+)\s+(pass|FAIL)$", line.strip())
        if m:
            out[(m.group(1), m.group(2))] = m.group(4)
    return out
