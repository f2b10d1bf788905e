#!/usr/bin/env bash
# make sanitize, after ctest: what LeakSanitizer suppressed in the run, from ctest's log of it
# (LastTest.log: every test's whole output). With print_suppressions=1 each process that matched a
# suppression prints at exit
#   Suppressions used:
#     count      bytes template
#         1         26 libcln.so
# lsan.supp's one line matches all of CLN by module (its comment says why no frame name can be
# matched); this holds it to CLN's start-up block: every table exactly that one row. Anything else
# is a CLN block leaked by our code, or a CLN that leaks differently (then see lsan.supp).
# Processes whose stderr a test captures (run_command) are not in the log; they fail their test on
# any unsuppressed leak as before, but their suppressed blocks are not counted here.
set -euo pipefail
log=${1:?usage: check_lsan_suppressions.sh BUILD/Testing/Temporary/LastTest.log}
expected='1 26 libcln.so'  # count, bytes, template: cln::cl_prin_globals_init_helper's one string
if [ ! -f "$log" ]; then
  echo "check_lsan_suppressions: no ctest log $log" >&2
  exit 1
fi
awk -v expected="$expected" '
  /^Suppressions used:/ { in_table = 1; tables++; next }
  in_table && /count +bytes +template/ { next }
  in_table && (/^-+$/ || NF == 0) { in_table = 0; next }
  in_table {
    if ($1 " " $2 " " $3 == expected && NF == 3) ok++
    else { bad++; print "check_lsan_suppressions: suppressed more than CLN'"'"'s start-up block: " $0 > "/dev/stderr" }
  }
  END {
    if (tables == 0) {
      print "check_lsan_suppressions: no process reported a suppression (expected one table per process that loads CLN:" > "/dev/stderr"
      print "  is print_suppressions=1 set? if CLN no longer leaks at start-up, remove leak:libcln.so from lsan.supp)" > "/dev/stderr"
      exit 1
    }
    if (bad > 0 || ok != tables) {
      printf "check_lsan_suppressions: %d of %d suppression tables are not exactly \"%s\" (count bytes template)\n", tables - ok, tables, expected > "/dev/stderr"
      exit 1
    }
    printf "LeakSanitizer: %d processes each suppressed CLN'"'"'s start-up block (%s: count, bytes, template) and nothing else\n", tables, expected
  }' "$log"
