#!/bin/sh
# Regenerates the bad .bifa files of this folder (committed; run by hand).
# 1112098369 = 0x42494641 ("BIFA"), project::kApplicationId.
# Each file's expected open() error code is listed in expected.txt.
set -eu
cd "$(dirname "$0")"
rm -f ./*.bifa
printf 'This is not a database, just text.\n' > not-sqlite.bifa
printf 'SQLite format' > short-header.bifa
sqlite3 newer-version.bifa "PRAGMA application_id = 1112098369; PRAGMA user_version = 99; CREATE TABLE future (x);"
sqlite3 other-app.bifa "CREATE TABLE contacts (name TEXT, phone TEXT); INSERT INTO contacts VALUES ('a', '1');"
# A healthy-looking Bifa file (right id and version) with enough pages to damage.
make_big() {
  sqlite3 "$1" "PRAGMA page_size = 512; PRAGMA application_id = 1112098369; PRAGMA user_version = 2;
    CREATE TABLE characters (id INTEGER PRIMARY KEY, label TEXT UNIQUE, traces TEXT);
    WITH RECURSIVE n(i) AS (SELECT 1 UNION ALL SELECT i + 1 FROM n WHERE i < 60)
    INSERT INTO characters (label, traces) SELECT 'c' || i, printf('{\"points\": \"%0200d\"}', i) FROM n;"
}
make_big truncated.bifa
size=$(wc -c < truncated.bifa)
head -c $((size / 2)) truncated.bifa > truncated.tmp && mv truncated.tmp truncated.bifa
make_big corrupt-page.bifa
# Overwrite two interior b-tree pages (pages 3 and 4 of 512 bytes) with junk.
printf '%01024d' 7 | dd of=corrupt-page.bifa bs=512 seek=2 conv=notrunc status=none
