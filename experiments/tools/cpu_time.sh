# Sourced by the reproduce scripts: print_cpu_time NAME DIR prints the CPU time of every child
# process the calling script has waited for. `times` reports the shell it runs in, so this must be
# sourced, not run (a subshell's counts start at zero); DIR holds the scratch file it reads back.
print_cpu_time() {
  times > "$2/.times"
  local user sys
  read -r user sys < <(tail -1 "$2/.times")
  awk -v n="$1" -v u="$user" -v s="$sys" 'function sec(t, m) { split(t, m, "m"); return m[1] * 60 + m[2] }
    BEGIN { printf "%s: this invocation took %.2f CPU h (user %.1f s + system %.1f s, every process it ran)\n",
            n, (sec(u) + sec(s)) / 3600, sec(u), sec(s) }'
}
