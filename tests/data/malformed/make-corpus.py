#!/usr/bin/env python3
"""Writes the malformed .isolab corpus of tests/reliability/test_malformed_files.cpp into this
folder (the files are committed; rerun after changing this script). Each file is the driver-seat
example with one thing broken. What each must report is in EXPECTED.tsv. The 50 MB file is made
by the test itself in a temporary folder, never committed."""
import json, os, random

here = os.path.dirname(os.path.abspath(__file__))
base_path = os.path.join(here, "..", "..", "..", "resources", "examples", "driver-seat.isolab")
BASE = open(base_path, "rb").read()
DOC = json.loads(BASE)


def put(name, data):
    if isinstance(data, str):
        data = data.encode("utf-8")
    with open(os.path.join(here, name + ".isolab"), "wb") as f:
        f.write(data)


def variant(name, edit):
    d = json.loads(BASE)
    edit(d)
    put(name, json.dumps(d, indent=2, allow_nan=True))


def text_variant(name, old, new):
    s = BASE.decode()
    assert old in s, old
    put(name, s.replace(old, new, 1))


# --- not JSON at all / broken syntax --------------------------------------------------------
put("empty", b"")
put("only-whitespace", b" \n\t \n")
put("truncated-half", BASE[: len(BASE) // 2])
put("truncated-after-key", BASE[: BASE.index(b'"added"') + len(b'"added"')])
put("truncated-in-string", BASE[: BASE.index(b"Driver seat") + 6])
put("unterminated-string", BASE.replace(b'"seat spring"', b'"seat spring', 1))
put("trailing-garbage", BASE + b"\nxyz\n")
put("trailing-comma", BASE.replace(b'"points": 200}', b'"points": 200,}', 1))
put("missing-comma", BASE.replace(b'"gravity": 9.81,', b'"gravity": 9.81', 1))
put("single-quotes", BASE.replace(b'"format": "isolab"', b"'format': 'isolab'", 1))
put("leading-zero-number", BASE.replace(b'"mass": 80', b'"mass": 080', 1))
put("nul-byte", BASE.replace(b'"gravity"', b'\x00"gravity"', 1))
random.seed(10)
put("binary-garbage", bytes(random.randrange(256) for _ in range(4096)))
put("png-header", b"\x89PNG\r\n\x1a\n" + bytes(random.randrange(256) for _ in range(200)))
put("utf16-le", b"\xff\xfe" + BASE.decode().encode("utf-16-le"))
# --- UTF-8 errors inside strings ------------------------------------------------------------
put("utf8-invalid-byte", BASE.replace(b"Driver seat", b"Driver \xff\xfe seat", 1))
put("utf8-overlong", BASE.replace(b"Driver seat", b"Driver \xc0\xaf seat", 1))
put("utf8-truncated-sequence", BASE.replace(b"Driver seat", b"Driver \xe2\x82 seat", 1))
# --- numbers JSON cannot hold ---------------------------------------------------------------
text_variant("huge-number", '"stiffness": 9128', '"stiffness": 1e400')
text_variant("huge-negative-number", '"range": [-0.06, 0.06]', '"range": [-1e400, 0.06]')
text_variant("nan-as-text", '"stiffness": 2000', '"stiffness": NaN')
text_variant("infinity-as-text", '"mass": 80', '"mass": Infinity')
text_variant("nan-as-string", '"stiffness": 2000', '"stiffness": "NaN"')
# --- deep nesting ---------------------------------------------------------------------------
put("deep-nesting-arrays", BASE.replace(b'"view": {}', b'"view": ' + b"[" * 10000 + b"]" * 10000, 1))
put("deep-nesting-objects",
    BASE.replace(b'"view": {}', b'"view": ' + b'{"a": ' * 10000 + b"0" + b"}" * 10000, 1))
# --- wrong types ----------------------------------------------------------------------------
put("top-level-array", b"[" + BASE + b"]")
put("top-level-string", b'"isolab"')
variant("payload-is-text", lambda d: d.__setitem__("payload", "80 kg"))
variant("mass-is-null", lambda d: d["payload"].__setitem__("mass", None))
variant("mass-is-list", lambda d: d["payload"].__setitem__("mass", [80]))
variant("original-is-object", lambda d: d.__setitem__("original", d["original"][0]))
variant("element-type-is-number", lambda d: d["added"][0].__setitem__("type", 5))
variant("count-is-bool", lambda d: d["added"][0].__setitem__("count", True))
variant("excitation-points-fraction", lambda d: d["excitation"].__setitem__("points", 200.5))
variant("range-is-number", lambda d: d.__setitem__("range", 0.06))
# --- versions -------------------------------------------------------------------------------
variant("version-from-the-future", lambda d: d.__setitem__("version", 99))
variant("version-huge", lambda d: d.__setitem__("version", 1e300))
variant("version-negative", lambda d: d.__setitem__("version", -1))
variant("version-fraction", lambda d: d.__setitem__("version", 0.5))
variant("version-is-text", lambda d: d.__setitem__("version", "1"))
variant("format-missing", lambda d: d.pop("format"))
# --- duplicate keys: the loader sees the last one -------------------------------------------
text_variant("duplicate-keys", '"mass": 80', '"mass": 80, "mass": -80')
# --- empty where elements are required ------------------------------------------------------
variant("range-empty", lambda d: d.__setitem__("range", []))
variant("series-no-elements", lambda d: d.__setitem__(
    "added", [{"type": "series", "elements": []}]))
variant("force-table-no-points", lambda d: d.__setitem__(
    "added", [{"type": "force_table", "points": []}]))
variant("expression-empty", lambda d: d.__setitem__("added", [{"type": "expression", "energy": ""}]))
variant("expression-syntax", lambda d: d.__setitem__(
    "added", [{"type": "expression", "energy": "q +* 2", "constants": {}}]))
# --- values out of bounds -------------------------------------------------------------------
variant("mass-zero", lambda d: d["payload"].__setitem__("mass", 0))
variant("excitation-points-huge", lambda d: d["excitation"].__setitem__("points", 1e9))
variant("constant-named-q", lambda d: d.__setitem__(
    "added", [{"type": "expression", "energy": "k*q^2", "constants": {"k": 1, "q": 2}}]))
variant("type-empty-string", lambda d: d["added"][0].__setitem__("type", ""))
text_variant("key-without-value", '"mass": 80', '"mass": }')
# --- a force table whose CSV is not a file --------------------------------------------------
variant("csv-is-dev-zero", lambda d: d.__setitem__("added", [{"type": "force_table", "points": "/dev/zero"}]))
variant("csv-is-a-folder", lambda d: d.__setitem__("added", [{"type": "force_table", "points": "/"}]))
variant("csv-missing-file", lambda d: d.__setitem__(
    "added", [{"type": "force_table", "points": "no-such-table-anywhere.csv"}]))
variant("csv-is-dev-stdin", lambda d: d.__setitem__("added", [{"type": "force_table", "points": "/dev/stdin"}]))
# --- multi-axis projects (version 2: axes, stack, stage_mass, same_as), from 3d-table --------
AXES = json.loads(open(os.path.join(here, "..", "..", "..", "resources", "examples",
                                    "3d-table.isolab"), "rb").read())


def axes_variant(name, edit):
    d = json.loads(json.dumps(AXES))
    edit(d)
    put(name, json.dumps(d, indent=2, allow_nan=True))


def both_same_as(d):
    d["axes"]["x"] = {"same_as": "y"}
    d["axes"]["y"] = {"same_as": "x"}


axes_variant("axes-same-as-cycle", both_same_as)
axes_variant("axes-same-as-itself", lambda d: d["axes"].__setitem__("y", {"same_as": "y"}))
axes_variant("axes-same-as-missing-axis", lambda d: (d["axes"].pop("x"), d.__setitem__("stack", ["y", "z"])))
axes_variant("axes-same-as-unknown", lambda d: d["axes"].__setitem__("y", {"same_as": "w"}))
axes_variant("axes-same-as-with-design", lambda d: d["axes"]["y"].__setitem__("original", []))
axes_variant("axes-unknown-axis", lambda d: d["axes"].__setitem__("w", d["axes"]["x"]))
axes_variant("axes-empty", lambda d: d.__setitem__("axes", {}))
axes_variant("axes-is-list", lambda d: d.__setitem__("axes", [d["axes"]["z"]]))
axes_variant("axes-axis-is-number", lambda d: d["axes"].__setitem__("z", 5))
axes_variant("axes-stack-missing-axis", lambda d: d.__setitem__("stack", ["x", "z"]))
axes_variant("axes-stack-twice", lambda d: d.__setitem__("stack", ["x", "y", "y", "z"]))
axes_variant("axes-stack-unknown-axis", lambda d: d.__setitem__("stack", ["x", "w", "z"]))
axes_variant("axes-stack-not-a-list", lambda d: d.__setitem__("stack", "x, y, z"))
axes_variant("axes-stack-absent", lambda d: d.pop("stack"))
axes_variant("axes-stack-without-axes", lambda d: d.pop("axes"))
axes_variant("axes-stage-mass-negative", lambda d: d["axes"]["x"].__setitem__("stage_mass", -6))
axes_variant("axes-stage-mass-text", lambda d: d["axes"]["z"].__setitem__("stage_mass", "3 kg"))
axes_variant("axes-same-as-stage-mass-negative", lambda d: d["axes"]["y"].__setitem__("stage_mass", -1))
axes_variant("axes-payload-mass-in-axis", lambda d: d["axes"]["z"]["payload"].__setitem__("mass", 50))
axes_variant("axes-payload-mass-missing", lambda d: d.__setitem__("payload", {}))
axes_variant("axes-orientation-at-top", lambda d: d["payload"].__setitem__("orientation", "vertical"))
axes_variant("axes-design-key-at-top", lambda d: d.__setitem__("original", []))
axes_variant("axes-gravity-in-axis", lambda d: d["axes"]["x"].__setitem__("gravity", 9.81))
axes_variant("axes-element-negative", lambda d: d["axes"]["x"]["added"][0].__setitem__("stiffness", -500))
axes_variant("axes-range-beyond-pendulum", lambda d: d["axes"]["x"].__setitem__("range", [-1.5, 1.5]))
axes_variant("axes-version-1", lambda d: d.__setitem__("version", 1))
