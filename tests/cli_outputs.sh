#!/usr/bin/env bash
# CLI outputs: --help on every verb, JSON that parses and carries the
# documented fields (docs/json.md), CSV headers.  Usage: cli_outputs.sh LOADHQ A7D
set -u
bin=$1; a7d=$2
fails=0; n=0
check() { n=$((n+1)); if ! eval "$2"; then echo "FAIL: $1"; fails=$((fails+1)); fi; }

for v in trim linearize modes; do
  check "$v --help" "\"$bin\" $v --help | grep -q usage"
done
check "top-level --help" "\"$bin\" --help | grep -q verbs"
check "unknown verb exits 2" "! \"$bin\" frobnicate 2>/dev/null; [ \$? -eq 0 ] && \"$bin\" frobnicate >/dev/null 2>&1; [ \$? -eq 2 ]"

pyjson() { python3 -c "import json,sys; d=json.load(sys.stdin); $1"; }
check "trim --json fields" "\"$bin\" trim \"$a7d\" --n 1,2,3 --json | pyjson \"c=d['cases']; assert len(c)==3; [c[0][k] for k in ['n','alpha_deg','beta_deg','phi_deg','phi_stab_deg','n_body','p_deg_s','q_deg_s','r_deg_s','delta_e_deg','delta_r_deg','delta_a_deg']]; assert abs(c[1]['alpha_deg']-7.47)<1e-3\""
check "modes --json fields" "\"$bin\" modes \"$a7d\" --n 1,2,3 --compat riemer1984 --json | pyjson \"c=d['cases']; assert [x['compat'] for x in c]==['riemer1984']*3; m=c[2]['modes']; names=[x['name'] for x in m]; assert sorted(names[:5])==sorted(['phugoid','short_period','dutch_roll','spiral','roll']), names; [m[0][k] for k in ['eigenvalue','omega_n','zeta','period_s','time_constant_s']]; assert c[0]['fcs']=='basic'\""
check "linearize --format json" "\"$bin\" linearize \"$a7d\" --n 2 --format json | pyjson \"assert len(d['A'])==8 and len(d['A'][0])==8 and len(d['B'][0])==3; assert d['states'][0]=={'name':'V','unit':'ft/s'}; assert d['inputs'][2]['name']=='delta_a'\""
check "linearize --format csv" "\"$bin\" linearize \"$a7d\" --n 2 --format csv | head -1 | grep -qx 'matrix,row,V,alpha,q,theta,beta,p,r,phi'"
check "linearize --format m" "\"$bin\" linearize \"$a7d\" --n 2 --format m | grep -q '^A = \\['"
check "trim --csv header" "\"$bin\" trim \"$a7d\" --n 1:3:0.5 --csv | head -1 | grep -q '^n,alpha_deg,beta_deg'"
check "trim --csv rows" "[ \$(\"$bin\" trim \"$a7d\" --n 1:3:0.5 --csv | wc -l) -eq 6 ]"
check "modes text names five modes" "[ \$(\"$bin\" modes \"$a7d\" --n 1,2,3 | grep -cE '^(PHUGOID|SHORT PERIOD|DUTCH ROLL|SPIRAL|ROLL)\$') -eq 5 ] && ! \"$bin\" modes \"$a7d\" --n 1,2,3 | grep -q 'not found'"

echo "$((n-fails)) passed, $fails failed"
[ "$fails" -eq 0 ]
