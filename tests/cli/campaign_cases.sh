#!/usr/bin/env bash
# The reliability campaign's cases (issue 35), kept as a regression script:
# each bad input through the command line, its exit status and the start
# of its one line on stderr. Run by `make test` (CTest
# Reliability.CampaignCases): GAITLAB is the executable, SOURCE the tree.
#   tests/cli/campaign_cases.sh GAITLAB SOURCE
set -u
g=${1:?usage: campaign_cases.sh GAITLAB SOURCE}
src=${2:?usage: campaign_cases.sh GAITLAB SOURCE}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
cd "$work"
failures=0
cases=0

# expect STATUS SUBSTRING ARGS...: the command exits STATUS within 20 s with
# one line on stderr containing SUBSTRING.
expect() {
  local status=$1 substring=$2
  shift 2
  cases=$((cases + 1))
  timeout 20 "$g" "$@" > out.txt 2> err.txt
  local got=$?
  local lines
  lines=$(wc -l < err.txt)
  if [[ $got -ne $status || $lines -ne 1 ]] || ! grep -qF -- "$substring" err.txt; then
    echo "FAILED: gaitlab $* -> status $got (want $status), $lines lines:" >&2
    sed 's/^/  /' err.txt >&2
    failures=$((failures + 1))
  fi
}

plan="$src/tests/report/fixtures/plan"
"$g" sample --out k.csv > /dev/null || exit 1
"$g" inverse --in k.csv --out t.csv > /dev/null || exit 1
cp -r "$plan" P
mkfifo pipe

# D1: a special file as --out is refused and kept.
expect 1 "pipe: exists and is a pipe" sample --out pipe
expect 1 "pipe: exists and is a pipe" inverse --in k.csv --out pipe
expect 1 "pipe: exists and is a pipe" simulate --torques t.csv --out pipe
[[ -p pipe ]] || { echo "FAILED: the pipe was replaced" >&2; failures=$((failures + 1)); }
# D2: an --out that is or holds an input.
expect 1 "is the plan input" replay --plan P --out P
expect 1 "holds the plan input" replay --plan P --out .
expect 1 "is the plan input" export-opensim --plan P --out P
expect 1 "is the plan input" sensitivity --plan P --out P
expect 1 "is the kinematics input" inverse --in k.csv --out k.csv
expect 1 "is the torques input" simulate --torques t.csv --out t.csv
[[ -f P/summary.json ]] || { echo "FAILED: the plan was replaced" >&2; failures=$((failures + 1)); }
# D5, D6: absurd angles; devices as inputs.
printf 't,th1,th2,th3,th4,th6\n' > a.csv
for i in 0 1 2 3 4 5 6 7; do printf '0.0%d,1.5,1.6,1.7,1.4,%s\n' "$i" "$([[ $i == 3 ]] && echo 1e308 || echo 1.57)" >> a.csv; done
expect 1 "lies outside +-1000 rad" inverse --in a.csv --differentiate spline --out o.csv
expect 1 "/dev/zero: is a character device" inverse --in /dev/zero --out o.csv
expect 1 "/dev/urandom: is a character device" simulate --torques /dev/urandom --out o.csv
expect 1 "/dev/zero: is a character device" export-opensim --trajectory /dev/zero --out x
# D7: absurd finite values, named.
expect 2 "--atol" replay --plan P --atol 1e300 --out r
printf '[model]\nM6 = 1e300\n' > heavy.ini
expect 1 "model.M6 = 1e+300" inverse --in k.csv --params heavy.ini --out o.csv
# D8: silently accepted values.
expect 2 "--torque-limit-unit" optimize --torque-limit-unit=bogus --out o
expect 2 "--scuff-depth" replay --plan P --scuff-depth=-1 --out r
expect 2 "--hyperextension-deg" replay --plan P --hyperextension-deg=-1 --out r
expect 2 "--tilt-deg" replay --plan P --tilt-deg=-5 --out r
expect 2 "fixed-tf-values" reproduce --fixed-tf-variants spec --fixed-tf-values=1e308 --out r
printf '[study]\nplan = P\nlevels = 0,,1\ntrials = 1\n[arm.a]\nside = direct\n' > s.ini
expect 1 "has an empty item" study s.ini --out st
printf '[study]\nplan = P\nlevels = 0\ntrials = 1\n[arm.a]\nside = direct\n[arms.white]\n' > s.ini
expect 1 "[arms.white]: not a section" study s.ini --out st
# D9: starts bounded.
expect 2 "--starts" optimize --starts=1000000000 --out o
# D11: outputs that cannot be a result.
expect 1 "name is empty" sample --out ""
expect 1 "named for two of the run's outputs" simulate --torques t.csv --out o.csv --events o.csv
expect 1 "working directory" optimize --max-evals 5 --out .

echo "campaign cases: $((cases - failures)) of $cases as expected"
[[ $failures -eq 0 ]]
