#!/usr/bin/env python3
"""Writes the labels.csv of each golden case. expected.csv (the induced grid)
is written by `bifa grid induce <case>/labels.csv -o <case>/expected.csv` and
checked by hand; the comments below say what the rows must be."""
import pathlib

HERE = pathlib.Path(__file__).parent
COLS = "CHAR,STROKE,SEGMENT,INPUT,HEADX,HEADY,TAILX,TAILY,STRKN,MAXX,MAXY,NTH,LENGX,LENGY,HEAD,TAIL,BEFORE1,NEXT1,BEFORE2,NEXT2,STYLE".split(",")
BASE = dict(zip(COLS, "永,1,1,A1,100,100,300,100,5,200,300,1,200,0,NULL,NULL,NULL,B1,NULL,C1,A1a".split(",")))


def write(case, rows):
    d = HERE / case
    d.mkdir(exist_ok=True)
    lines = [",".join(COLS)]
    for k, r in enumerate(rows):
        full = dict(BASE, SEGMENT=str(k + 1), **r)
        lines.append(",".join(full[c] for c in COLS))
    (d / "labels.csv").write_text("\n".join(lines) + "\n")


# Three A1 styles by LENGX; the gaps (45, 60] and (140, 160] hold the round
# thresholds 50 and 150.
rows = [dict(LENGX=str(v), STYLE="A1g") for v in (10, 20, 30, 40, 45)]
rows += [dict(LENGX=str(v), STYLE="A1a") for v in range(60, 141, 10)]
rows += [dict(LENGX=str(v), STYLE="A1c") for v in range(160, 301, 20)]
write("lengx-thresholds", rows)

# B1 by what its head touches: A1T -> B1f, anything else -> B1a. The row
# for the rest reads "!A1T" (shorter than "C1H or NULL"), and a touch no
# example had (say B2H) falls in it.
rows = [dict(INPUT="B1", HEAD="A1T", HEADY=str(50 + 10 * k), STYLE="B1f") for k in range(4)]
rows += [dict(INPUT="B1", HEAD="NULL", HEADY=str(50 + 10 * k), STYLE="B1a") for k in range(4)]
rows += [dict(INPUT="B1", HEAD="C1H", HEADY=str(90 + 10 * k), STYLE="B1a") for k in range(2)]
write("head-touch", rows)

# Two INPUT codes: A1 has one style (one row, INPUT only), D1 turns on
# being the last segment (NTH =STRKN / !=STRKN); NEXT1 is B1 throughout (not
# real data, where the last segment's NEXT1 is NULL) so that only NTH = STRKN
# tells the styles apart.
rows = [dict(INPUT="A1", LENGX=str(60 + 20 * k), STYLE="A1a") for k in range(3)]
rows += [dict(INPUT="D1", NTH=str(n), STRKN="5", STYLE=("D1b" if n == 5 else "D1a"))
         for n in (1, 2, 3, 4, 5)]
rows += [dict(INPUT="D1", NTH=str(n), STRKN=str(n), STYLE="D1b") for n in (2, 3, 7)]
write("two-inputs", rows)
