# Shared by thread_profile.sh, ab_threads.sh and roofline.sh (sourced, not run): the 24,000-disc
# tile they time, one pinned driver run, and the median of a column of numbers.

# The tile of cost_growth.sh: a generated 1,500-disc specimen (seed 1) tiled 16 times, made with
# $BUILD's scaling program if missing. Sets PACKING (unless given).
tile_packing() {
    local res=benchmarks/results
    local base=$res/packing_growth_1500_seed1.txt
    PACKING=${PACKING:-$res/packing_growth_1500_seed1_x16.txt}
    [ -s "$PACKING" ] && return
    [ -x "$BUILD/benchmarks/scaling" ] || cmake --build "$BUILD" --target scaling
    [ -s "$base" ] || OMP_NUM_THREADS=1 "$BUILD/benchmarks/scaling" pack 1500 1 "$base"
    "$BUILD/benchmarks/scaling" tile "$base" 16 "$PACKING"
}

# $1 driver, $2 scene, $3 threads -> wall seconds of $STEPS steps on $PACKING (automatic dt, 50
# warm-up steps), pinned: CPU 0, or CPUs 0..threads-1 with OMP_PROC_BIND=true.
timed_run() {
    local cpus=0
    [ "$3" -ge 2 ] && cpus=0-$(($3 - 1))
    taskset -c "$cpus" env OMP_NUM_THREADS="$3" OMP_PROC_BIND=true \
        "$1" run "$PACKING" "$2" "$STEPS" "$3" 0 50 | cut -d, -f6
}

median() { sort -g | awk '{ a[NR] = $1 } END { print NR % 2 ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1]) }'; }
