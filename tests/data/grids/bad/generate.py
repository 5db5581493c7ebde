#!/usr/bin/env python3
"""Regenerates the bad-input CSV files and MANIFEST.tsv (run in this folder).

Each file is marked should-fail or should-load, with the diagnostic code the
grids_test expects first among errors (or present, for should-load) and its
1-based line and byte column. Positions are computed here independently of
the C++ reader."""
cols = "INPUT HEADX HEADY TAILX TAILY STRKN MAXX MAXY NTH LENGX LENGY HEAD TAIL BEFORE1 NEXT1 BEFORE2 NEXT2 STYLE".split()
H = ','.join(cols)
man = []


def row(**kw):
    cells = {c: '' for c in cols}
    cells['INPUT'] = 'A1'
    cells['STYLE'] = 'A1a'
    cells.update(kw)
    return [cells[c] for c in cols]


def join(r):
    return ','.join(r)


def emit(name, data, expect, code, line, col, note):
    open(name, 'wb').write(data if isinstance(data, bytes) else data.encode())
    man.append(f"{name}\t{expect}\t{code}\t{line}\t{col}\t{note}")


def cellcase(name, code, col, cell, tokoff, note):
    r = row(**{col: cell})
    i = cols.index(col)
    start = len(','.join(r[:i])) + (1 if i > 0 else 0)
    emit(name, H + '\n' + join(r) + '\n', 'should-fail', code, 2, start + tokoff + 1, note)


cellcase('unknown-attribute.csv', 'condition.unknown-attribute', 'NTH', '=FOO', 1, 'NTH =FOO')
cellcase('out-of-domain.csv', 'condition.out-of-domain', 'LENGX', '>500', 1, 'LENGX beyond 400')
cellcase('trailing-or.csv', 'condition.syntax', 'TAIL', 'B1B or', 6, 'expected a code after or')
cellcase('part-not-allowed.csv', 'condition.part-not-allowed', 'BEFORE1', 'C1T', 0, 'neighbour with a part')
cellcase('bare-number.csv', 'condition.syntax', 'STRKN', '4', 0, 'bare number, expected an operator')
cellcase('null-input.csv', 'condition.null-not-allowed', 'INPUT', 'NULL', 0, 'INPUT never NULL')
cellcase('unknown-code.csv', 'condition.unknown-code', 'HEAD', 'TINN', 0, 'OCR garble left in')
r = row(LENGX='">=50 ""x"""')
line = join(r)
emit('quoted-cell-error.csv', H + '\n' + line + '\n', 'should-fail', 'condition.syntax', 2,
     line.index('""x') + 1, 'error inside a quoted cell; the column counts raw bytes')
r = row(STYLE='A1z')
line = join(r)
emit('unknown-style.csv', H + '\n' + line + '\n', 'should-fail', 'grid.unknown-style', 2, line.index('A1z') + 1, 'A1 has a..k')
r = row()
line = join(r)
emit('wrong-field-count.csv', H + '\n' + line + '\n' + ','.join(r[:-1]) + '\n', 'should-fail', 'csv.field-count', 3, 1, '17 fields')
emit('unterminated-quote.csv', H + '\n' + line + '\nA1,"B1B or\n', 'should-fail', 'csv.unterminated-quote', 3, 4, 'quote never closed')
emit('text-after-quote.csv', H + '\nA1,"<5"x' + line[3:] + '\n', 'should-fail', 'csv.text-after-quote', 2, 8, '"<5"x')
emit('quote-in-field.csv', H + '\nA1,a"b' + line[3:] + '\n', 'should-fail', 'csv.quote-in-field', 2, 5, 'a"b unquoted')
emit('bare-cr.csv', H + '\n' + line + '\rA1\n', 'should-fail', 'csv.bare-cr', 2, len(line) + 1, 'lone CR')
rn = join(row(HEAD='NULL'))
emit('bad-utf8.csv', (H + '\n').encode() + rn.replace('NULL', 'NU\xffLL', 1).encode('latin1') + b'\n',
     'should-fail', 'csv.bad-utf8', 2, rn.index('NULL') + 3, '0xFF byte')
emit('overlong-utf8.csv', (H + '\n').encode() + b'A1,\xc0\xaf' + line[3:].encode() + b'\n',
     'should-fail', 'csv.bad-utf8', 2, 4, 'overlong encoding of /')
h2 = H.replace('MAXX', 'MAXZ')
emit('unknown-header.csv', h2 + '\n' + line + '\n', 'should-fail', 'csv.unknown-column', 1, h2.index('MAXZ') + 1, 'MAXZ')
h3 = H.replace(',NEXT2', '')
emit('missing-column.csv', h3 + '\n' + ','.join(r[:-2] + [r[-1]]) + '\n', 'should-fail', 'csv.missing-column', 1, 1, 'no NEXT2')
h4 = H.replace('HEADX,HEADY', 'HEADY,HEADX')
emit('column-order.csv', h4 + '\n' + line + '\n', 'should-fail', 'csv.column-order', 1, h4.index('HEADY') + 1, 'HEADY before HEADX')
emit('empty.csv', '', 'should-fail', 'csv.empty', 1, 1, 'no records')
emit('blank-line.csv', H + '\n' + line + '\n\n', 'should-fail', 'csv.field-count', 3, 1, 'an empty line is a 1-field record')
# Tolerable, non-canonical input: loads, reported as info.
emit('crlf.csv', H + '\r\n' + line + '\r\n', 'should-load', 'csv.non-canonical', 1, 1, 'CRLF')
emit('needless-quotes.csv', H + '\n"A1"' + line[2:] + '\n', 'should-load', 'csv.non-canonical', 1, 1, '"A1"')
emit('no-final-newline.csv', H + '\n' + line, 'should-load', 'csv.non-canonical', 2, len(line) + 1, 'no LF at end')
emit('bom.csv', '\ufeff' + H + '\n' + line + '\n', 'should-load', 'csv.non-canonical', 1, 1, 'UTF-8 BOM')
rb = join(row(INPUT='B1'))
emit('style-input-mismatch.csv', H + '\n' + rb + '\n', 'should-load', 'grid.style-input-mismatch', 2, len(rb) - 2, 'B1 row concluding A1a: a warning only')
open('MANIFEST.tsv', 'w').write('# file\texpect\tdiagnostic code\tline\tcolumn (bytes, 1-based)\tnote\n' + '\n'.join(man) + '\n')
