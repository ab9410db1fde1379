"""The "where each seed equation lives" table of docs/architecture.md, generated from the
citations in the source comments (scripts/gen-doc-tables.sh loads this file: its BLOCKS).

Every citation of the seed in include/, src/ and data/*.yaml (the library and the data; cli/
only prints) -- eq(s) B37, B74-B86,
C38, D23-D33, 2.13, 5.3 (also bare B78, C13, D55 in a comment), Table(s) 2-2, 3-2..3-6,
Figure(s) F1-F46, G24, (program) line(s) 330-470 -- is attributed to the function, type or
macro it sits in or documents (C), or to the key and item it annotates (YAML).  Chapter III
of the seed calls MIL-F-8785C's figures "Figure 1-3" and Higham's paper has a "Table 2": those
take no letter or no dash and are not matched.
"""
import os
import re

ITEM = r"[A-D]?\d+(?:\.\d+)?"
RANGE = ITEM + r"(?:\s*[-–]\s*" + ITEM + r")?"
EQ = re.compile(r"\beq(?:uation)?s?\.?\s+(" + RANGE + r"(?:\s*(?:,|and|/)\s*" + RANGE + r")*)")
BARE = re.compile(r"(?<![\w.(/-])([BCD]\d{2,3})(?:\s*[-–]\s*([BCD]?\d{2,3}))?(?![\w(])")
LINES = re.compile(r"\blines?\s+(\d{3,4}(?:\s*[-–]\s*\d{3,4})?(?:\s*(?:,|and)\s*\d{3,4}"
                   r"(?:\s*[-–]\s*\d{3,4})?)*)")
TABLE = re.compile(r"\bTables?\s+(\d-\d+)(?:\s*(\.\.|[-–]|and|,)\s*(\d-\d+))?")
FIGURE = re.compile(r"\bFigures?\s+([A-G]\d+)(?:\s*[-–]\s*([A-G]?\d+))?")


def _ranges(s, pat):
    return [r.strip() for r in re.split(r"\s*(?:,|and|/)\s*", s) if re.fullmatch(pat, r.strip())]


def refs_in(text, comment):
    out = []
    for m in EQ.finditer(text):
        for r in _ranges(m.group(1), RANGE):
            r = re.sub(r"\s*[-–]\s*", "-", r)
            out.append(("eqs " if "-" in r else "eq ") + r)
    if comment:
        for m in BARE.finditer(text):
            r = m.group(1) + ("-" + m.group(2) if m.group(2) else "")
            k = ("eqs " if m.group(2) else "eq ") + r
            if k not in out:
                out.append(k)
    for m in LINES.finditer(text):
        for r in _ranges(m.group(1), r"\d{3,4}(?:\s*[-–]\s*\d{3,4})?"):
            r = re.sub(r"\s*[-–]\s*", "-", r)
            out.append(("program lines " if "-" in r else "program line ") + r)
    for m in TABLE.finditer(text):
        if m.group(3):
            out.append("Tables %s..%s" % (m.group(1), m.group(3)) if m.group(2) in ("..", "-", "–")
                       else "Table " + m.group(1))
            if m.group(2) in ("and", ","):
                out.append("Table " + m.group(3))
        else:
            out.append("Table " + m.group(1))
    for m in FIGURE.finditer(text):
        out.append("Figures %s-%s" % (m.group(1), m.group(2)) if m.group(2)
                   else "Figure " + m.group(1))
    return out


def _split_c(line, in_comment):
    """(code without comments and strings, comment text, string text, in_comment after)."""
    code, comm, strs, i = [], [], [], 0
    while i < len(line):
        if in_comment:
            j = line.find("*/", i)
            if j < 0:
                comm.append(line[i:])
                break
            comm.append(line[i:j])
            i, in_comment = j + 2, False
        elif line.startswith("/*", i):
            i, in_comment = i + 2, True
        elif line.startswith("//", i):
            comm.append(line[i + 2:])
            break
        elif line[i] == '"':
            j = i + 1
            while j < len(line) and line[j] != '"':
                j += 2 if line[j] == "\\" else 1
            strs.append(line[i + 1:j])
            code.append('""')
            i = j + 1
        elif line[i] == "'":
            j = line.find("'", i + 1 + (line[i + 1] == "\\" if i + 1 < len(line) else 0))
            code.append("' '")
            i = (j if j > 0 else len(line) - 1) + 1
        else:
            code.append(line[i])
            i += 1
    return "".join(code), " ".join(comm), " ".join(strs), in_comment


FUNC = re.compile(r"^(?:[A-Za-z_][\w\s\*]*?[\s\*])?([A-Za-z_]\w*)\s*\(")


def scan_c(path):
    """[(ref, entity)] of one C file."""
    out, pending, depth, in_comment = [], [], 0, False
    cur, cand, seen_code, block_refs = None, None, False, []
    for line in open(path, encoding="utf-8"):
        code, comm, strs, in_comment = _split_c(line.rstrip("\n"), in_comment)
        refs = refs_in(comm, True) + refs_in(strs, False)
        stripped = code.strip()
        if depth == 0:
            if not seen_code and not stripped:
                out += [(r, "(file header)") for r in refs]
                continue
            if stripped.startswith("#"):
                seen_code = True
                m = re.match(r"#\s*define\s+(\w+)", stripped)
                if m:
                    out += [(r, m.group(1)) for r in pending + refs]
                    pending = []
                continue
            pending += refs
            if stripped:
                seen_code = True
                if 'extern "C"' in stripped:
                    continue
                m = FUNC.match(stripped)
                if m and not stripped.startswith(("typedef", "struct", "enum", "return")):
                    cand = m.group(1)
                if ";" in stripped and "{" not in stripped:
                    if cand:      # a prototype (headers)
                        out += [(r, cand) for r in pending]
                        pending = []
                    cand = None if stripped.endswith(";") else cand
        else:
            if cur:
                out += [(r, cur) for r in refs]
            else:
                block_refs += refs
        opens, closes = stripped.count("{"), stripped.count("}")
        if depth == 0 and opens > closes:
            cur = cand
            if cur:
                out += [(r, cur) for r in pending]
                pending = []
            cand = None
        depth = max(0, depth + opens - closes)
        if depth == 0 and closes and not cur:
            m = re.search(r"}\s*(\w+)\s*;", stripped)
            name = m.group(1) if m else None
            if name:
                out += [(r, name) for r in pending + block_refs]
                pending = []
            else:
                pending += block_refs
            block_refs = []
        if depth == 0 and closes:
            cur = None
    out += [(r, "(file)") for r in pending]
    return out


def scan_yaml(path):
    """[(ref, key.path[item])] of one YAML file: a comment line documents the next entry."""
    out, pending, keys, seen = [], [], {}, False
    for line in open(path, encoding="utf-8"):
        body, _, comm = line.rstrip("\n").partition("#")
        refs = refs_in(comm, True)
        if not body.strip():
            if seen:
                pending += refs
            else:
                out += [(r, "(file header)") for r in refs]
            continue
        seen = True
        ind = len(body) - len(body.lstrip(" -"))
        m = re.match(r"\s*(?:-\s+)?\{?\s*(\w[\w-]*)\s*:", body)
        # an item of a list is named by its name: key ("- name: X" or "- {name: X, ...}")
        name = re.search(r"\bname:\s*([\w-]+)", body) if re.match(r"\s*-\s", body) else None
        if m:
            keys = {k: v for k, v in keys.items() if k < ind}
            keys[ind] = m.group(1)
        path_ = ".".join(keys[k] for k in sorted(keys) if k < ind or not name)
        if name:
            path_ = ".".join(keys[k] for k in sorted(keys) if k < ind) + "[%s]" % name.group(1)
        out += [(r, path_) for r in pending + refs]
        pending = []
    return out


def _key(ref):
    kind, _, rest = ref.partition(" ")
    first = re.split(r"[-.]{1,2}(?=[A-D]?\d)", rest.replace("lines ", "").replace("line ", ""))[0]
    if kind in ("eq", "eqs"):
        m = re.match(r"([A-D]?)(\d+)(?:\.(\d+))?", first)
        app = m.group(1)
        order = 0 if not app else " BCD".index(app)
        return (order, int(m.group(2)), int(m.group(3) or 0), ref)
    if kind.startswith("Table"):
        a, b = rest.split("..")[0].split("-")
        return (4, int(a), int(b), ref)
    if kind.startswith("Figure"):
        return (5, ord(rest[0]), int(re.match(r"[A-G](\d+)", rest).group(1)), ref)
    n = re.search(r"\d+", rest)
    return (6, int(n.group(0)), 0, ref)


def seed_refs():
    root = ROOT
    found = {}
    for top in ("include", "src", "data"):
        for d, _, fs in sorted(os.walk(os.path.join(root, top))):
            for f in sorted(fs):
                p = os.path.join(d, f)
                rel = os.path.relpath(p, root)
                if f.endswith((".c", ".h")):
                    hits = scan_c(p)
                elif f.endswith(".yaml") and top == "data":
                    hits = scan_yaml(p)
                else:
                    continue
                for ref, ent in hits:
                    lst = found.setdefault(ref, [])
                    if (rel, ent) not in lst:
                        lst.append((rel, ent))
    lines = ["| seed | where (file: function, type, macro or data entry) |", "|---|---|"]
    for ref in sorted(found, key=_key):
        by_file = {}
        for rel, ent in found[ref]:
            by_file.setdefault(rel, []).append(ent)
        cells = []
        for rel in by_file:
            ents = [e for e in by_file[rel] if not e.startswith("(")]
            cells.append("`%s`%s" % (rel, (" " + ", ".join("`%s`" % e for e in ents))
                                     if ents else ""))
        lines.append("| %s | %s |" % (ref, "; ".join(cells)))
    return "\n".join(lines) + "\n"


BLOCKS = {"architecture-seed-refs": seed_refs}


def architecture_names_every_file():
    """docs/architecture.md names every file of src/, include/loadhq/ and cli/ (one line each)."""
    root = ROOT
    page = open(os.path.join(root, "docs/architecture.md"), encoding="utf-8").read()
    missing = []
    for top in ("src", "include", "cli"):
        for d, _, fs in sorted(os.walk(os.path.join(root, top))):
            for f in sorted(fs):
                if not f.endswith((".c", ".h")):
                    continue
                rel = os.path.relpath(os.path.join(d, f), root)
                # the verbs are named together as cli/cmd_*.c
                if re.match(r"cli/cmd_\w+\.c$", rel):
                    continue
                if "`%s`" % rel not in page:
                    missing.append("docs/architecture.md does not name %s (give it a line in its "
                                   "layer)" % rel)
    return missing


CHECKS = [architecture_names_every_file]
