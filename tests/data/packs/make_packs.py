#!/usr/bin/env python3
"""Regenerates tests/data/packs/golden/ and hostile/ (issue 15).

    python3 tests/data/packs/make_packs.py build/bin/bifa

golden/mini.bifapack/ is `bifa pack export mini-style -o ...` (the test
checks that exporting again gives the same bytes). Every hostile case starts
from that golden tree and breaks one thing; where the break is not about the
checksums, the manifest is re-hashed so the case fails for its own reason.
Each case folder holds EXPECT ("should fail <code>") and `pack/` or
`pack.zip`. Deterministic: the same golden pack gives the same cases.
"""
import hashlib, json, os, shutil, struct, subprocess, sys, zipfile

HERE = os.path.dirname(os.path.abspath(__file__))
GOLDEN = os.path.join(HERE, "golden", "mini.bifapack")
HOSTILE = os.path.join(HERE, "hostile")


def read_tree(root):
    tree = {}
    for d, _, files in os.walk(root):
        for f in files:
            p = os.path.join(d, f)
            tree[os.path.relpath(p, root).replace(os.sep, "/")] = open(p, "rb").read()
    return tree


def rehash(tree):
    m = json.loads(tree["manifest.json"])
    m["files"] = {p: {"sha256": hashlib.sha256(b).hexdigest(), "size": len(b)}
                  for p, b in sorted(tree.items()) if p != "manifest.json"}
    tree["manifest.json"] = (json.dumps(m, indent=2, ensure_ascii=False) + "\n").encode()
    return tree


def edit_manifest(tree, fn):
    m = json.loads(tree["manifest.json"])
    fn(m)
    tree["manifest.json"] = (json.dumps(m, indent=2, ensure_ascii=False) + "\n").encode()
    return tree


def add_rules(tree, text):
    tree["rules.clp"] = tree["rules.clp"] + text.encode()
    return rehash(tree)


def write_case(name, code, tree=None, zip_entries=None, patch=None):
    d = os.path.join(HOSTILE, name)
    shutil.rmtree(d, ignore_errors=True)
    os.makedirs(d)
    open(os.path.join(d, "EXPECT"), "w").write("should fail " + code + "\n")
    if tree is not None:
        for p, b in tree.items():
            f = os.path.join(d, "pack", p)
            os.makedirs(os.path.dirname(f), exist_ok=True)
            open(f, "wb").write(b)
        return
    z = os.path.join(d, "pack.zip")
    with zipfile.ZipFile(z, "w", zipfile.ZIP_STORED) as zf:
        for entry in zip_entries:
            name_, data = entry[0], entry[1]
            info = zipfile.ZipInfo(name_, date_time=(2000, 1, 1, 0, 0, 0))
            info.create_system = 3  # Unix
            info.external_attr = (entry[2] if len(entry) > 2 else 0o100644) << 16
            zf.writestr(info, data)
    if patch:
        b = bytearray(open(z, "rb").read())
        patch(b)
        open(z, "wb").write(bytes(b))


def patch_bytes(old, new):
    def fn(b):
        data = bytes(b)
        assert data.count(old) >= 1, old
        b[:] = data.replace(old, new)
    return fn


def patch_size(size):
    """Sets the uncompressed size of the first entry, local header and central directory."""
    def fn(b):
        local = bytes(b).find(b"PK\x03\x04")
        central = bytes(b).find(b"PK\x01\x02")
        struct.pack_into("<I", b, local + 22, size)
        struct.pack_into("<I", b, central + 24, size)
    return fn


def main():
    bifa = sys.argv[1]
    shutil.rmtree(GOLDEN, ignore_errors=True)
    os.makedirs(os.path.dirname(GOLDEN), exist_ok=True)
    subprocess.run([bifa, "pack", "export", os.path.join(HERE, "mini-style"), "-o", GOLDEN], check=True)
    g = read_tree(GOLDEN)
    shutil.rmtree(HOSTILE, ignore_errors=True)
    os.makedirs(HOSTILE)
    T = lambda: dict(g)

    t = T(); t["grid.csv"] = t["grid.csv"].replace(b"<50", b"<60"); write_case("wrong-checksum", "pack.checksum", t)
    write_case("newer-format", "manifest.newer-format",
               edit_manifest(T(), lambda m: m.update(format="bifa-pack/3")))
    t = T(); p = json.loads(t["profiles.json"]); del p["profiles"]["B1a"]
    t["profiles.json"] = (json.dumps(p, indent=1, ensure_ascii=False) + "\n").encode()
    write_case("missing-profile", "pack.missing-profile", rehash(t))
    write_case("unknown-manifest-key", "manifest.unknown-key",
               edit_manifest(T(), lambda m: m.update(signature="trust me")))
    t = T(); t["notes.txt"] = b"not in the manifest\n"; write_case("unlisted-file", "pack.unlisted-file", t)
    t = T(); del t["README.md"]; write_case("missing-file", "pack.missing-file", t)
    write_case("schema-mismatch", "manifest.schema-mismatch",
               edit_manifest(T(), lambda m: m["attributes"][1].update(unit="mm")))
    write_case("declared-2gb", "pack.too-large",
               edit_manifest(T(), lambda m: m["files"]["rules.clp"].update(size=2147483648)))
    write_case("bad-name", "manifest.bad-name", edit_manifest(T(), lambda m: m.update(name="../../etc")))

    rule = '\n(defrule evil (segment (id ?id))\n  =>\n  {})\n'
    write_case("calls-system", "rules.forbidden-function", add_rules(T(), rule.format('(system "touch /tmp/bifa-pwned")')))
    write_case("calls-open", "rules.forbidden-function",
               add_rules(T(), '\n(defrule evil (segment (id ?id))\n  (test (open "/etc/passwd" f "r"))\n  =>)\n'))
    write_case("calls-load", "rules.forbidden-function", add_rules(T(), rule.format('(load "/tmp/evil.clp")')))
    write_case("load-in-str-cat", "rules.forbidden-function",
               add_rules(T(), rule.format('(eval (str-cat "(lo" "ad \\"/tmp/evil.clp\\")"))')))
    write_case("nested-eval", "rules.forbidden-function", add_rules(
        T(), '\n(defrule evil (segment (id ?id))\n  (test (eq 1 (+ 0 (eval "(eval \\"(system \\\\\\"ls\\\\\\")\\")"))))\n  =>)\n'))
    write_case("build", "rules.forbidden-function",
               add_rules(T(), rule.format('(build "(defrule x => (system \\"ls\\"))")')))
    write_case("deffunction", "rules.forbidden-construct",
               add_rules(T(), '\n(deffunction helper () (system "ls"))\n'))
    write_case("defglobal", "rules.forbidden-construct", add_rules(T(), '\n(defglobal ?*x* = (system "ls"))\n'))
    write_case("defmodule", "rules.forbidden-construct", add_rules(T(), '\n(defmodule EVIL (export ?ALL))\n'))
    write_case("module-qualified", "rules.module-name",
               add_rules(T(), rule.format('(MAIN::system "ls")')))
    write_case("foreign-template", "rules.foreign-template",
               add_rules(T(), rule.format('(assert (initial-fact))')))
    write_case("unterminated-string", "clips.unterminated-string", add_rules(T(), '\n(defrule evil "never closed\n'))
    write_case("infinite-loop", "pack.run-limit", add_rules(
        T(), '\n(deftemplate tick (slot n))\n(defrule start (segment (id ?id)) => (assert (tick (n 0))))\n'
             '(defrule loop ?t <- (tick (n ?n)) => (retract ?t) (assert (tick (n (+ ?n 1)))))\n'))

    good = [(p, b) for p, b in sorted(g.items())]
    write_case("zip-slip", "pack.parent-path", zip_entries=good + [("../evil.txt", b"outside\n")])
    write_case("zip-absolute-path", "pack.absolute-path", zip_entries=good + [("/tmp/bifa-evil.txt", b"outside\n")])
    write_case("zip-symlink", "pack.symlink", zip_entries=good + [("link", b"/etc/passwd", 0o120777)])
    write_case("zip-non-utf8-name", "pack.bad-name", zip_entries=good + [("XXzz.txt", b"x\n")],
               patch=patch_bytes(b"XXzz.txt", b"\xff\xfezz.txt"))
    write_case("zip-declared-2gb", "pack.too-large", zip_entries=[("README.md", b"small\n")] + good[1:],
               patch=patch_size(2147483648))
    write_case("zip-duplicate-name", "pack.duplicate-name", zip_entries=good + [("grid.csv", b"again\n")])
    d = os.path.join(HOSTILE, "zip-not-a-zip"); os.makedirs(d)
    open(os.path.join(d, "EXPECT"), "w").write("should fail pack.zip\n")
    open(os.path.join(d, "pack.zip"), "wb").write(b"PK\x03\x04 this is not a zip file\n")


if __name__ == "__main__":
    main()
