#!/usr/bin/env bash
# The Python example that reproduces seed 001's Table 2 (examples/python/seed001_table2.py) prints
# the same figures as `variplan-cli reproduce seed001-table2` (CTest: python_example_seed001_table2).
#   check-example.sh PYTHON EXAMPLE VARIPLAN_CLI
set -euo pipefail
python=$1 example=$2 cli=$3
work=$(mktemp -d); trap 'rm -rf "$work"' EXIT
"$python" "$example" >"$work/python.txt"
"$cli" reproduce seed001-table2 >"$work/cli.txt"
cat "$work/python.txt"
# Table 2's rows: NDisc NPrimal NDual and our tT, energy, APEq, APIneq (the CPU seconds differ run to run).
ours() { awk '/^Table 2/{on=1} on && /^ +[0-9]+ +[0-9]+ +[0-9]+ /{print $1, $2, $3, $(NF-3), $(NF-2), $(NF-1), $NF} /^$/{if(on)exit}' "$1"; }
ours "$work/python.txt" >"$work/python-rows.txt"
ours "$work/cli.txt" >"$work/cli-rows.txt"
[ "$(wc -l <"$work/cli-rows.txt")" = 4 ] || { echo "FAIL: reproduce printed no Table 2 rows"; exit 1; }
diff "$work/cli-rows.txt" "$work/python-rows.txt" || { echo "FAIL: the Python example's Table 2 differs from variplan-cli reproduce"; exit 1; }
# The converged rows: tT, energy and objective of the AL and Ipopt at N = 10, 20, 30.
cli_rows=$(awk '/^Converged/{on=1} on && /^ +[0-9]+ +(al|ipopt) +optimal/{print $1, $2, $5, $6, $7}' "$work/cli.txt")
py_rows=$(awk '/^Converged/{on=1} on && /^ +[0-9]+ +(al|ipopt) +optimal/{print $1, $2, $4, $5, $6}' "$work/python.txt")
[ -n "$cli_rows" ] && [ "$cli_rows" = "$py_rows" ] || { echo "FAIL: converged rows differ:"; echo "$cli_rows"; echo "--"; echo "$py_rows"; exit 1; }
echo "OK: the Python example prints reproduce's Table 2 and converged rows"
