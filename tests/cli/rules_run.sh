#!/usr/bin/env bash
# material.rule reaches the solver: one small specimen per rule. The paper's rule writes no "rule" key
# (the goldens stay the same documents), another rule is written and read back, the rules' runs
# differ once particles fail, and an unknown rule is refused in one line naming the field.
set -euo pipefail
. "$(dirname "$0")/common.bash"
fail() { echo "FAIL: $*" >&2; exit 1; }
ok() { echo "ok   $*"; }

small='"geometry": {"width": 0.012, "height": 0.024}, "numerics": {"steps": 300}, "loading": {"platen_velocity": 2.0}'
for rule in $("$ROCKSPH" rules --names); do
  echo "{$small, \"material\": {\"rule\": \"$rule\"}}" > "$rule.json"
  "$ROCKSPH" run --scheme 4 --threads 1 --quiet --config "$rule.json" --out "$rule" >/dev/null
done
jq -e '.parameters.material | has("rule") | not' shu2020/result.json >/dev/null || fail "the paper's rule wrote a rule key"
for rule in hold_sigma3 cohesionless; do
  jq -e --arg r "$rule" '.parameters.material.rule == $r' "$rule/result.json" >/dev/null || fail "$rule: not in result.json"
  jq -e '.summary.ae_total > 0' "$rule/result.json" >/dev/null || fail "$rule: no failure in the small specimen"
  [ "$(jq -r .summary.fingerprint "$rule/result.json")" != "$(jq -r .summary.fingerprint shu2020/result.json)" ] ||
    fail "$rule: the same final state as the paper's rule"
  # The parameters block repeats the run.
  jq .parameters "$rule/result.json" > again.json
  "$ROCKSPH" run --scheme 4 --threads 1 --quiet --config again.json --out "again_$rule" >/dev/null
  [ "$(jq -r .summary.fingerprint "again_$rule/result.json")" = "$(jq -r .summary.fingerprint "$rule/result.json")" ] ||
    fail "$rule: its parameters block does not repeat the run"
  ok "$rule: written, read back, repeated bit for bit, and not the paper's final state"
done
ok "the paper's rule: no rule key in result.json"

echo "{$small, \"material\": {\"rule\": \"mohr\"}}" > bad.json
set +e
"$ROCKSPH" run --scheme 4 --config bad.json --out bad > bad.out 2> bad.err
rc=$?
set -e
[ "$rc" -eq 2 ] && [ "$(wc -l < bad.err)" -eq 1 ] && grep -q 'material.rule' bad.err && grep -q 'hold_sigma3' bad.err ||
  { cat bad.err; fail "an unknown rule: exit $rc"; }
[ ! -e bad/result.json ] || fail "an unknown rule wrote a result"
ok "an unknown rule -> exit 2: $(cat bad.err)"
echo "rules_run.sh: all passed"
