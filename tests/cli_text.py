"""Checks of loadhq's text outputs (issue 14 item 5) against independent
references: each function reads files cli_text.sh wrote and raises on a
mismatch.  Usage: python3 cli_text.py CHECK ARGS..."""
import cmath
import json
import math
import re
import sys


def factors_value(text, s):
    """The value at s of a product written as cmd_tf.c writes it:
    K s^k (s + a) (s - a) (s^2 + b s + c) ..."""
    v = 1.0 + 0j
    rest = text.strip()
    m = re.match(r'^([-+0-9.eE]+)\s*', rest)
    if m:
        v *= float(m.group(1))
        rest = rest[m.end():]
    for tok in re.findall(r'\([^)]*\)|s\^\d+|\bs\b|\b1\b', rest):
        if tok == '1':
            continue
        if tok == 's':
            v *= s
            continue
        m = re.fullmatch(r's\^(\d+)', tok)
        if m:
            v *= s ** int(m.group(1))
            continue
        m = re.fullmatch(r'\(s\^2 ([+-]) ([0-9.eE+-]+) s \+ ([0-9.eE+-]+)\)', tok)
        if m:
            b = float(m.group(2)) * (1 if m.group(1) == '+' else -1)
            v *= s * s + b * s + float(m.group(3))
            continue
        m = re.fullmatch(r'\(s\^2 \+ ([0-9.eE+-]+)\)', tok)
        if m:
            v *= s * s + float(m.group(1))
            continue
        m = re.fullmatch(r'\(s ([+-]) ([0-9.eE+-]+)\)', tok)
        if m:
            a = float(m.group(2))
            v *= s + a if m.group(1) == '+' else s - a
            continue
        raise AssertionError('factor %r is not in the documented form' % tok)
    return v


def g_of(line, s):
    body = line.split('G(s) =', 1)[1]
    num, den = body.split(' / [', 1)
    assert den.rstrip().endswith(']'), line
    return factors_value(num, s) / factors_value(den.rstrip()[:-1], s)


def tf_vs_bode(tf_txt, bode_json, ncancel):
    """Both factored forms of `tf` against the response of `bode` (one
    Hessenberg solve per frequency, an independent method): the factors are
    printed to 6 digits, ~25 of them, so |G| agrees within ~1e-4 relative:
    0.005 dB, and the phase (mod 360) within 0.02 deg."""
    ncancel = int(ncancel)
    lines = [l for l in open(tf_txt) if 'G(s) =' in l]
    assert len(lines) == (2 if ncancel else 1), lines
    text = open(tf_txt).read()
    if ncancel:
        assert 'after cancelling %d pole-zero pairs' % ncancel in text, text
    b = json.load(open(bode_json))['cases'][0]
    for w, mag, ph in zip(b['omega_rad_s'], b['magnitude_db'], b['phase_deg']):
        for l in lines:
            g = g_of(l, 1j * w)
            assert abs(20 * math.log10(abs(g)) - mag) < 5e-3, (l[:40], w, mag)
            d = (math.degrees(cmath.phase(g)) - ph + 180.0) % 360.0 - 180.0
            assert abs(d) < 0.02, (w, ph, d)


LIT = r"'(?:[^'\n]|'')*'"
STREXPR = r"(?:%s|\[%s(?: char\(\d+\) %s)*\])" % (LIT, LIT, LIT)


def parse_m(path):
    """The subset of Octave/MATLAB a --format m file uses: comments, numeric
    matrices [..; ..], eye(n), zeros(r, c), cell arrays of single-quoted
    strings ('' a quote; ['a' char(N) 'b'] a control character), and
    `name = name;` aliases.  Anything else fails."""
    src = open(path, encoding='utf-8').read()
    env = {}
    i = 0
    pat = re.compile(
        r"\s*(?:%%[^\n]*\n"
        r"|(?P<name>[A-Za-z_]\w*) = (?:"
        r"\[\n(?P<mat>(?:(?: [-0-9.eE+]+)+;\n)*)\];\n"
        r"|eye\((?P<eye>\d+)\);\n"
        r"|zeros\((?P<zr>\d+), (?P<zc>\d+)\);\n"
        r"|\{(?P<cell>(?:%s(?:, %s)*)?)\};\n"
        r"|(?P<alias>[A-Za-z_]\w*);\n))" % (STREXPR, STREXPR))
    while i < len(src):
        m = pat.match(src, i)
        assert m and m.end() > i, 'not valid at byte %d: %r' % (i, src[i:i + 60])
        i = m.end()
        name = m.group('name')
        if not name:
            continue
        if m.group('mat') is not None:
            env[name] = [[float(x) for x in row.rstrip(';').split()]
                         for row in m.group('mat').splitlines()]
        elif m.group('eye'):
            n = int(m.group('eye'))
            env[name] = [[1.0 if r == c else 0.0 for c in range(n)] for r in range(n)]
        elif m.group('zr'):
            env[name] = [[0.0] * int(m.group('zc')) for _ in range(int(m.group('zr')))]
        elif m.group('cell') is not None:
            out = []
            for s in re.findall(STREXPR, m.group('cell')):
                parts = re.findall(r"(%s)|char\((\d+)\)" % LIT, s)
                out.append(''.join(p[0][1:-1].replace("''", "'") if p[0] else chr(int(p[1]))
                                   for p in parts))
            env[name] = out
        else:
            env[name] = env[m.group('alias')]
    return env


def m_vs_json(mfile, jfile):
    """--format m against --format json (17 significant digits): every entry
    that is 0 or below 1e-15 x its matrix's largest |entry| is written 0,
    every other agrees to the 15 digits written; C = I, D = 0; the names and
    units are the JSON's.  Prints how many noise entries were written 0."""
    env = parse_m(mfile)
    d = json.load(open(jfile))
    n, nu = len(d['states']), len(d['inputs'])
    noise = 0
    for key in ('A', 'B'):
        M, J = env[key], d[key]
        assert len(M) == n and all(len(r) == len(J[0]) for r in M), key
        big = max(abs(x) for r in J for x in r)
        for r in range(n):
            for c in range(len(J[0])):
                x, y = M[r][c], J[r][c]
                if abs(y) < 1e-15 * big:
                    assert x == 0.0, (key, r, c, x, y)
                    noise += y != 0
                else:
                    assert abs(x - y) <= 1e-14 * abs(y), (key, r, c, x, y)
    assert env['C'] == [[1.0 if r == c else 0.0 for c in range(n)] for r in range(n)]
    assert env['D'] == [[0.0] * nu for _ in range(n)]
    assert env['states'] == [s['name'] for s in d['states']] == env['outputs']
    assert env['state_units'] == [s['unit'] for s in d['states']] == env['output_units']
    assert env['inputs'] == [u['name'] for u in d['inputs']]
    assert env['input_units'] == [u['unit'] for u in d['inputs']]
    return noise


def m_names(mfile, *want):
    """NAME=a|b|c: the cell array NAME holds a, b, c (\\t a tab)."""
    env = parse_m(mfile)
    for kv in want:
        k, v = kv.split('=', 1)
        v = v.replace('\\t', '\t')
        got = env[k]
        assert got == v.split('|'), (k, got, v)


def sim_summary(text, csv, step):
    """The summary of `sim --format text` against the same run's CSV
    (every sample, 10 digits), reduced here by the documented definitions;
    the summary prints 4 significant digits: 1e-3 relative (and 1e-9
    absolute); times are samples: exact to the printed digits."""
    rows = [l.rstrip('\n').split(',') for l in open(csv)]
    head, data = rows[0], [[float(x) for x in r] for r in rows[1:]]
    t = [r[0] for r in data]
    T = t[-1]
    summ = {}
    on = False
    for l in open(text):
        if l.startswith('  output '):
            on = True
            continue
        if on and l.strip():
            f = l.split()
            if f[6] == 'not':
                f = f[:6] + ['not settled'] + f[8:]
            summ[f[0]] = f
    assert len(summ) == len(head) - 1, (len(summ), head)
    close = lambda a, b: abs(a - b) <= 1e-3 * abs(b) + 1e-9
    for j, name in enumerate(head[1:], 1):
        key = {'n_z_g': 'n_z', 'a_y_ft_s2': 'a_y', 'delta_e_rad': 'delta_e',
               'delta_r_rad': 'delta_r', 'delta_a_rad': 'delta_a'}.get(name, name)
        f = summ[key]
        unit = f[1]
        k = 180.0 / math.pi if unit in ('deg', 'deg/s') else 1.0
        y = [r[j] * k for r in data]
        y0, yf = y[0], y[-1]
        ip = max(range(len(y)), key=lambda i: (abs(y[i] - y0), -i))
        assert close(float(f[2]), y0) and close(float(f[3]), y[ip]), (key, f, y0, y[ip])
        assert abs(float(f[4]) - t[ip]) <= 1e-9 + 1e-3 * t[ip], (key, f, t[ip])
        assert close(float(f[5]), yf), (key, f, yf)
        ch, ex = abs(yf - y0), abs(y[ip] - y0)
        band = 0.02 * (ch if step == '1' and ch > 0 else ex)
        if band == 0:
            assert f[6] == '-', (key, f)
            continue
        ks = len(y) - 1
        while ks > 0 and abs(y[ks - 1] - yf) <= band:
            ks -= 1
        if t[ks] > t[0] + 0.5 * (T - t[0]):
            assert f[6] == 'not settled', (key, f, t[ks])
            assert f[7] == '-'
            continue
        assert abs(float(f[6]) - t[ks]) <= 1e-9 + 1e-3 * t[ks], (key, f, t[ks])
        if step == '1' and yf != y0:
            beyond = max(y) - yf if yf > y0 else yf - min(y)
            over = 100.0 * max(beyond, 0.0) / abs(yf - y0)
            assert abs(float(f[7]) - over) <= 1e-2 * over + 1e-9, (key, f, over)
        else:
            assert f[7] == '-', (key, f)


def modes_why(text, jfile):
    """Each unnamed root `modes` lists where a row is not found is a root the
    JSON names `other` (eigenvalues at the 4 digits printed)."""
    d = json.load(open(jfile))
    others = [m['eigenvalue'] for c in d['cases'] for m in c['modes'] if m['name'] == 'other']
    seen = 0
    for l in open(text):
        m = re.match(r'\s+n = [0-9.]+ g: unnamed roots? (.*)', l)
        if not m:
            continue
        for r in re.findall(r'([-0-9.e+]+)(?: \+- ([0-9.e+-]+)i)? \(', m.group(1)):
            re_, im = float(r[0]), float(r[1]) if r[1] else 0.0
            assert any(abs(o[0] - re_) <= 1e-3 * abs(re_) + 1e-12 and
                       abs(abs(o[1]) - im) <= 1e-3 * im + 1e-12 for o in others), (r, others)
            seen += 1
    assert seen > 0


if __name__ == '__main__':
    r = globals()[sys.argv[1]](*sys.argv[2:])
    if r is not None:
        print(r)
