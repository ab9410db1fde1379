#!/usr/bin/env python3
"""CSV of modes, eigvec, tf and hq (issue 14 item 6).

Each verb's --csv against its own --json for the same command: the header
is the one docs/json.md gives (its ```csv VERB block), every row has the
header's number of fields (RFC 4180, read by Python's csv module), and each
field holds the JSON's value: numbers equal to the last bit (both are
written with the JSON's %.15g; a JSON null is an empty field), strings
equal after the CSV reader's unquoting, a formula-like name neutralised by
a leading apostrophe (docs/exit-status.md).

Usage: cli_csv.py LOADHQ SOURCE_DIR TMPDIR
"""
import csv
import io
import json
import re
import subprocess
import sys

bin_, root, tmp = sys.argv[1], sys.argv[2], sys.argv[3]
A = root + "/data/a7d.yaml"
fails = 0
checks = 0


def fail(msg):
    global fails
    fails += 1
    print("FAIL: " + msg)


def run(args):
    r = subprocess.run([bin_] + args, capture_output=True)
    if r.returncode != 0:
        raise RuntimeError("loadhq %s: exit %d: %s" % (" ".join(args), r.returncode,
                                                      r.stderr.decode()[:300]))
    return r.stdout.decode("utf-8")


doc = open(root + "/docs/json.md", encoding="utf-8").read()
headers = {m.group(1): m.group(2).strip().split(",")
           for m in re.finditer(r"^```csv (\S+)\n(.*?)\n```", doc, re.M | re.S)}


def csv_field(v):
    """what the CSV field of JSON value v reads back as"""
    if v is None:
        return ""
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return "'" + v if v[:1] in ("=", "+", "-", "@", "\t", "\r") else v
    return v


def same(field, want):
    if isinstance(want, (int, float)) and not isinstance(want, bool):
        try:
            return float(field) == float(want)
        except ValueError:
            return False
    return field == want


# JSON document -> the rows the CSV must hold, as dicts by column
def modes_rows(d):
    for c in d["cases"]:
        for m in c["modes"]:
            yield {"n": c["n"], "fcs": c["fcs"], "compat": c["compat"],
                   "alpha_deg": c["alpha_deg"], "n_states": c["n_states"], "mode": m["name"],
                   "eigenvalue_re_per_s": m["eigenvalue"][0],
                   "eigenvalue_im_per_s": m["eigenvalue"][1],
                   **{k: m[k] for k in ("omega_n_rad_s", "zeta", "period_s", "time_constant_s",
                                        "t_half_s", "t_double_s", "aircraft_participation",
                                        "dominant_state")}}


def eigvec_rows(d):
    for c in d["cases"]:
        for m in c["modes"]:
            for s in m["components"]:
                yield {"n": c["n"], "fcs": c["fcs"], "compat": c["compat"], "mode": m["name"],
                       "eigenvalue_re_per_s": m["eigenvalue"][0],
                       "eigenvalue_im_per_s": m["eigenvalue"][1], "reference": m["reference"],
                       "state": s["state"], "dimensional_re": s["dimensional"][0],
                       "dimensional_im": s["dimensional"][1], "magnitude": s["magnitude"],
                       "phase_deg": s["phase_deg"]}


def tf_rows(d):
    head = {k: d[k] for k in ("n", "fcs", "compat", "output", "output_unit", "input",
                              "input_unit", "gain", "bode_gain", "origin_order", "static_gain")}
    for p in d["poles"]:
        yield dict(head, root="pole", re_per_s=p[0], im_per_s=p[1], cancelled="")
    for z in d["zeros"]:
        yield dict(head, root="zero", re_per_s=z[0], im_per_s=z[1],
                   cancelled=z in d["cancelled"])


def hq_rows(d):
    overall = {(o["n"], o["fcs"]): o["level"] for o in d["overall"]}
    for r in d["results"]:
        yield dict({k: d[k] for k in ("class", "category", "compat", "roll_model")},
                   **{k: r[k] for k in ("n", "fcs", "criterion", "paragraph", "mode", "value",
                                        "level", "boundary", "confirmed")},
                   overall_level=overall[(r["n"], r["fcs"])])


ROWS = {"modes": modes_rows, "eigvec": eigvec_rows, "tf": tf_rows, "hq": hq_rows}

# a package whose configuration name a spreadsheet would read as a formula,
# whose block -r8 (a control-system state: a dominant_state, an output of tf)
# starts with '-' too, and whose pedal's unit holds a comma and a quote
hostile = tmp + "/hostile.yaml"
text = open(A, encoding="utf-8").read().replace("delta_r8", "-r8")
text = re.sub(r"^    yaw-stab: ", "    -yaw: ", text, count=1, flags=re.M)
text = text.replace("delta_rp: lb ", "delta_rp: 'l,b\"q' ")
open(hostile, "w", encoding="utf-8").write(text)

CASES = [
    ["modes", A, "--n", "1,2", "--fcs", "basic,full"],
    ["modes", hostile, "--n", "2", "--fcs", "-yaw"],
    ["modes", root + "/data/f16.yaml"],
    ["eigvec", A, "--n", "1,2", "--fcs", "basic,full"],
    ["eigvec", A, "--n", "2", "--units", "si"],
    ["tf", A, "--n", "2", "--out", "alpha", "--in", "delta_e"],
    ["tf", A, "--n", "2", "--fcs", "full", "--out", "n_z", "--in", "delta_ep"],
    ["tf", hostile, "--n", "2", "--fcs", "-yaw", "--out", "-r8", "--in", "delta_rp"],
    ["hq", A, "--n", "1,2", "--fcs", "basic,full", "--roll-input", "10"],
]

for args in CASES:
    verb = args[0]
    what = "loadhq " + " ".join(a.replace(root + "/", "").replace(tmp + "/", "") for a in args)
    checks += 1
    try:
        d = json.loads(run(args + ["--json"]))
        out = run(args + ["--csv"])
        same_fmt = run(args + ["--format", "csv"])
    except (RuntimeError, ValueError) as e:
        fail("%s: %s" % (what, e))
        continue
    if out != same_fmt:
        fail("%s: --csv and --format csv differ" % what)
    rows = list(csv.reader(io.StringIO(out, newline=""), strict=True))
    head = headers.get(verb)
    if head is None:
        fail("docs/json.md has no ```csv %s block" % verb)
        continue
    if rows[0] != head:
        fail("%s: header %s, docs/json.md gives %s" % (what, rows[0], head))
        continue
    want = list(ROWS[verb](d))
    if len(rows) - 1 != len(want):
        fail("%s: %d rows, the JSON has %d" % (what, len(rows) - 1, len(want)))
        continue
    for i, (r, w) in enumerate(zip(rows[1:], want)):
        if len(r) != len(head):
            fail("%s: row %d has %d fields, the header %d" % (what, i + 1, len(r), len(head)))
            break
        got = dict(zip(head, r))
        bad = [k for k, v in w.items() if not same(got[k], csv_field(v))]
        if bad:
            fail("%s: row %d: %s" % (what, i + 1,
                 ", ".join("%s CSV %r JSON %r" % (k, got[k], w[k]) for k in bad[:4])))
            break
    if verb == "eigvec":  # the unit column: the state's unit per the reference's
        units = {(s["name"]): s["unit"] for s in
                 json.loads(run(["linearize", args[1], "--n", "2", "--json"] +
                                 (["--units", "si"] if "si" in args else [])))["states"]}
        for r in rows[1:]:
            g = dict(zip(head, r))
            if g["dimensional_unit"] != "%s per %s" % (units[g["state"]], units[g["reference"]]):
                fail("%s: dimensional_unit %r for %s/%s" % (what, g["dimensional_unit"],
                                                           g["state"], g["reference"]))
                break

# the hostile names are neutralised and quoted, not taken as formulas
checks += 1
out = run(["modes", hostile, "--n", "2", "--fcs", "-yaw", "--csv"])
out_tf = run(["tf", hostile, "--n", "2", "--fcs", "-yaw", "--out", "beta", "--in", "delta_rp",
              "--csv"])
if ",\"'-yaw\"," not in out or "\"'-r8\"" not in out or "\"l,b\"\"q\"" not in out_tf:
    fail("modes --csv: the formula-like names are not neutralised: %r" % out[:400])

print("%d/%d passed" % (checks - fails, checks))
sys.exit(1 if fails else 0)
