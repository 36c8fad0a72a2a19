#!/usr/bin/env python3
"""One JUnit XML file for CI from several: CTest's (--output-junit) and Catch2's (-r junit).

Usage: junit_merge.py OUT NAME=FILE [NAME=FILE ...]

Each input's <testsuite> elements go under one <testsuites> root, renamed NAME (NAME.suite when
an input holds several) and each test case's classname prefixed with NAME, so that CI lists the
sanitizer pass apart from the plain run. An input that is missing or unreadable (a run that
crashed before writing it) becomes a suite with one failed test case saying so: a crash must not
vanish from the report.
"""
import sys
import xml.etree.ElementTree as ET


def suites_of(name, path):
    try:
        root = ET.parse(path).getroot()
    except (OSError, ET.ParseError) as e:
        s = ET.Element("testsuite", name=name, tests="1", failures="1", errors="0")
        case = ET.SubElement(s, "testcase", name="report written", classname=name)
        ET.SubElement(case, "failure", message=f"no readable JUnit report {path}: {e}")
        return [s]
    found = [root] if root.tag == "testsuite" else root.findall("testsuite")
    for i, s in enumerate(found):
        s.set("name", name if len(found) == 1 else f"{name}.{s.get('name', i)}")
        for case in s.iter("testcase"):
            case.set("classname", f"{name}.{case.get('classname', '')}".rstrip("."))
    return found


def main(argv):
    if len(argv) < 3 or any("=" not in a for a in argv[2:]):
        print(__doc__.strip(), file=sys.stderr)
        return 2
    out = ET.Element("testsuites")
    totals = {"tests": 0, "failures": 0, "errors": 0}
    for arg in argv[2:]:
        name, path = arg.split("=", 1)
        for s in suites_of(name, path):
            # Counted from the cases: Catch2 2.x puts its assertion count in `tests`.
            cases = list(s.iter("testcase"))
            counts = {"tests": len(cases),
                      "failures": sum(c.find("failure") is not None for c in cases),
                      "errors": sum(c.find("error") is not None for c in cases)}
            for k, v in counts.items():
                s.set(k, str(v))
                totals[k] += v
            out.append(s)
    for k, v in totals.items():
        out.set(k, str(v))
    ET.ElementTree(out).write(argv[1], encoding="utf-8", xml_declaration=True)
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
