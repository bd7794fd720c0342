#!/usr/bin/env python3
# SPDX-License-Identifier: GPL-3.0-or-later
"""Lists the tests a ctest run skipped, each with the reason the test gave.

    tools/skipped_tests.py JUNIT_XML [--fail-on-skip] [--allow FILE] [--allow-regex RE]...

JUNIT_XML is what `ctest --output-junit` wrote. A skipped GoogleTest prints
"FILE:LINE: Skipped" and then its message; a script test prints "... skipped: why".
With --fail-on-skip (CI, where every prerequisite is installed and ../shared is present)
any skip not matched by a line of the allow file fails the run (exit 1). The allow file
holds one Python regular expression per line, matched against "TEST: REASON"; text after
" # " is the reason the skip is acceptable, and blank lines and lines starting with # are
ignored.
"""
import argparse
import re
import sys
import xml.etree.ElementTree as ET


def skip_reason(output: str) -> str:
    lines = output.splitlines()
    for i, line in enumerate(lines):
        # GoogleTest: "path/to/test.cpp:42: Skipped", the message on the following lines.
        if re.search(r":\d+: Skipped$", line.strip()):
            message = []
            for following in lines[i + 1:]:
                if following.startswith("[  SKIPPED ]") or following.startswith("["):
                    break
                message.append(following.strip())
            text = " ".join(m for m in message if m)
            if text:
                return text
    for line in lines:
        match = re.search(r"\bskipped: (.+)$", line)
        if match:
            return match.group(1).strip()
    return "(the test printed no reason)"


def skipped_tests(junit_path: str):
    root = ET.parse(junit_path).getroot()
    for case in root.iter("testcase"):
        status = case.get("status", "")
        skipped = case.find("skipped")
        if skipped is None and status not in ("notrun", "disabled"):
            continue
        out = case.findtext("system-out") or ""
        reason = skip_reason(out)
        if reason.startswith("(") and skipped is not None and skipped.get("message"):
            reason = skipped.get("message")
        yield case.get("name", "?"), reason


def read_allow(path: str):
    patterns = []
    with open(path, encoding="utf-8") as f:
        for number, line in enumerate(f, 1):
            body = line.split(" # ", 1)[0].strip()
            if not body or body.startswith("#"):
                continue
            try:
                patterns.append(re.compile(body))
            except re.error as e:
                sys.exit(f"{path}:{number}: not a regular expression: {e}")
    return patterns


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("junit")
    parser.add_argument("--fail-on-skip", action="store_true")
    parser.add_argument("--allow", help="file of allowed skips (regex per line)")
    parser.add_argument("--allow-regex", action="append", default=[],
                        help="one more allowed skip (regex on 'TEST: REASON')")
    args = parser.parse_args()
    try:
        skips = list(skipped_tests(args.junit))
    except (OSError, ET.ParseError) as e:
        print(f"skipped_tests: {args.junit}: {e}", file=sys.stderr)
        return 1
    allow = read_allow(args.allow) if args.allow else []
    allow += [re.compile(r) for r in args.allow_regex]
    unexpected = []
    if skips:
        print(f"{len(skips)} test(s) skipped:")
    for name, reason in skips:
        line = f"{name}: {reason}"
        allowed = any(p.search(line) for p in allow)
        print(f"  skipped  {line}{'  (allowed)' if allowed else ''}")
        if not allowed:
            unexpected.append(line)
    if not skips:
        print("no test skipped")
    if args.fail_on_skip and unexpected:
        print(f"{len(unexpected)} skip(s) where every test must run (set up with "
              "tools/setup.sh --with-test-tools; shared data beside the checkout)",
              file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
