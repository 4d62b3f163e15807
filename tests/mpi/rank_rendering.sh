# Sourced by the MPI job tests: rank_rendering OUT RANK waits (up to 30 s) until the job started
# with "--out OUT/frames" has rank RANK running and tile 0_1 written, and prints that rank's pid
# (nothing when it never got there).
rank_rendering() {
  local out=$1 rank=$2 victim=""
  for _ in $(seq 1 150); do
    for p in $(pgrep -f -- "--out $out/frames"); do
      if tr '\0' '\n' < "/proc/$p/environ" 2>/dev/null | grep -qx "OMPI_COMM_WORLD_RANK=$rank"; then victim=$p; fi
    done
    [ -n "$victim" ] && [ -n "$(ls "$out/frames" 2>/dev/null | grep tile_0_1 | head -1)" ] && break
    sleep 0.2
  done
  echo "$victim"
}
