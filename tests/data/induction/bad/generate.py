#!/usr/bin/env python3
"""Writes the bad-input folder of the bifa-labels reader and its MANIFEST.tsv.
Each file: should-load or should-fail, the diagnostic expected, and its line
and byte column (computed here, so they stay true when a file changes)."""
import pathlib

HERE = pathlib.Path(__file__).parent
HEADER = "CHAR,STROKE,SEGMENT,INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE"
COLS = HEADER.split(",")
BASE = "永,1,1,A1,100,100,300,100,5,200,300,1,200,0,NULL,NULL,NULL,B1,NULL,C1,A1a".split(",")


def row(**change):
    r = list(BASE)
    for k, v in change.items():
        r[COLS.index(k)] = v
    return r


def column_of(fields, name):
    """1-based byte column of field `name` in a record."""
    i = COLS.index(name)
    return len(",".join(fields[:i]).encode()) + (2 if i else 1)


cases = []


def case(name, expect, code, lines, line=0, col=0, note=""):
    (HERE / name).write_bytes(("\n".join(lines) + ("\n" if lines else "")).encode())
    cases.append((name, expect, code, line, col, note))


case("good.csv", "should-load", "-", [HEADER, ",".join(BASE), ",".join(row(LENGX="40", STYLE="A1g"))], note="two examples")
r = row(STYLE="A1x")
case("unknown-style.csv", "should-fail", "labels.unknown-style", [HEADER, ",".join(r)], 2, column_of(r, "STYLE"), "A1x is not in Figure 4.5")
case("unknown-column.csv", "should-fail", "labels.unknown-column", [HEADER + ",FOO", ",".join(BASE) + ",1"], 1, len(HEADER) + 2, "FOO")
h = HEADER.replace(",LENGY", "")
case("missing-column.csv", "should-fail", "labels.missing-column", [h, ",".join(BASE[:13] + BASE[14:])], 1, 1, "no LENGY")
case("duplicate-column.csv", "should-fail", "labels.duplicate-column", [HEADER + ",STYLE", ",".join(BASE) + ",A1a"], 1, len(HEADER) + 2, "STYLE twice")
a, b = row(CHAR="一"), row(CHAR="二", STYLE="A1b")
case("contradiction.csv", "should-fail", "labels.contradiction", [HEADER, ",".join(a), ",".join(row(LENGX="40", STYLE="A1g")), ",".join(b)], 2, 0, "same attributes, A1a and A1b")
case("agreeing-duplicates.csv", "should-load", "-", [HEADER, ",".join(BASE), ",".join(row(CHAR="一"))], note="the same example twice, one style: fine")
case("one-example.csv", "should-load", "labels.one-example", [HEADER, ",".join(BASE)], 0, 0, "a warning")
case("header-only.csv", "should-fail", "labels.empty", [HEADER], 0, 0, "no examples")
case("zero-bytes.csv", "should-fail", "csv.empty", [], 1, 1, "no records at all")
r = row(LENGX="abc")
case("bad-number.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "LENGX"), "LENGX abc")
r = row(HEADX="500")
case("out-of-domain.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "HEADX"), "HEADX beyond 400")
r = row(STRKN="5.5")
case("non-integer.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "STRKN"), "STRKN 5.5")
r = row(HEAD="B1X")
case("bad-touch.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "HEAD"), "part X")
r = row(NEXT1="B1T")
case("neighbour-part.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "NEXT1"), "a neighbour has no part")
r = row(INPUT="NULL")
case("null-input.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "INPUT"), "INPUT never NULL")
r = row(STYLE="B1a")
case("style-mismatch.csv", "should-load", "labels.style-input-mismatch", [HEADER, ",".join(r), ",".join(row(LENGX="40", STYLE="A1g"))], 2, column_of(r, "STYLE"), "a warning")
case("field-count.csv", "should-fail", "labels.field-count", [HEADER, ",".join(BASE[:-1])], 2, 1, "one field short")
case("no-identity.csv", "should-load", "-", [",".join(COLS[3:]), ",".join(BASE[3:]), ",".join(row(LENGX="40", STYLE="A1g")[3:])], note="CHAR, STROKE, SEGMENT are optional")
cols = COLS[3:][::-1]
vals = BASE[3:][::-1]
case("any-order.csv", "should-load", "-", [",".join(cols), ",".join(vals), ",".join(row(LENGX="40", STYLE="A1g")[3:][::-1])], note="columns in any order")
r = row(STYLE="")
case("empty-style.csv", "should-fail", "labels.unknown-style", [HEADER, ",".join(r), ",".join(row(LENGX="40", STYLE="A1g"))], 2, column_of(r, "STYLE"), "STYLE left empty (an --ask-out row not yet confirmed)")
r = row(STROKE="0")
case("zero-stroke.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "STROKE"), "strokes count from 1")
r = row(LENGX="nan")
case("nan.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "LENGX"), "not a finite number")
r = row(HEADY="inf")
case("infinity.csv", "should-fail", "labels.bad-value", [HEADER, ",".join(r)], 2, column_of(r, "HEADY"), "not a finite number")
r = row(STYLE="a1a")
case("lower-case-style.csv", "should-fail", "labels.unknown-style", [HEADER, ",".join(r)], 2, column_of(r, "STYLE"), "codes are case-sensitive")
case("lower-case-column.csv", "should-fail", "labels.unknown-column", [HEADER.replace("LENGX", "lengx"), ",".join(BASE)], 1, column_of(COLS, "LENGX"), "column names are case-sensitive")
# Two contradiction groups, one of them three styles on one segment: each
# group one error, every line listed, all five examples kept.
case("contradictions-three-ways.csv", "should-fail", "labels.contradiction",
     [HEADER, ",".join(row(CHAR="一")), ",".join(row(CHAR="二", STYLE="A1b")), ",".join(row(CHAR="三", STYLE="A1c")),
      ",".join(row(CHAR="四", LENGX="40", STYLE="A1g")), ",".join(row(CHAR="五", LENGX="40", STYLE="A1a"))], 2, 0,
     "two groups: A1a/A1b/A1c and A1g/A1a")
case("crlf.csv", "should-load", "-", [HEADER + "\r", ",".join(BASE) + "\r", ",".join(row(LENGX="40", STYLE="A1g")) + "\r"], note="CRLF line ends")
case("quoted.csv", "should-load", "-", [HEADER, ",".join('"' + f + '"' for f in BASE), ",".join(row(CHAR='"永,一"', LENGX="40", STYLE="A1g"))], note="every field quoted; a quoted comma in CHAR")
(HERE / "bad-utf8.csv").write_bytes((HEADER + "\n").encode() + b"\xff,1,1\n")
cases.append(("bad-utf8.csv", "should-fail", "csv.bad-utf8", 2, 1, "not UTF-8"))

with open(HERE / "MANIFEST.tsv", "w") as m:
    m.write("# file\texpect\tdiagnostic code (- = none)\tline (0 = any)\tcolumn (bytes, 1-based; 0 = any)\tnote\n")
    for c in cases:
        m.write("\t".join(str(x) for x in c) + "\n")
