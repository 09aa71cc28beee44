# Shared by the peer, roofline, thread and cost-growth scripts (sourced, not run): how they build
# the timing driver (benchmarks/peers/mhbs_driver.cpp), the packing they time, one pinned run, and
# the median of a column of numbers. Source after ROOT (the repository) is set.

# Compiler flags of every timed build: the ones the docs' speed figures were measured with.
BENCH_CXXFLAGS=${CXXFLAGS:--O3 -DNDEBUG -march=native -mprefer-vector-width=256 -fno-math-errno -fno-trapping-math}

# build_driver SRC OUT [extra flags...]: mhbs_driver.cpp of the tree SRC (the work tree, or a
# commit's `git archive`) compiled against that tree's headers into OUT.
build_driver() {
    local src=$1 out=$2
    shift 2
    # shellcheck disable=SC2086  # the flags are words
    g++ $BENCH_CXXFLAGS "$@" -std=c++20 -fopenmp -I "$src/include" -I /usr/include/eigen3 \
        "$src/benchmarks/peers/mhbs_driver.cpp" -lfmt -o "$out"
}

# pinned THREADS COMMAND...: COMMAND with THREADS OpenMP threads bound to CPU 0 (1 thread) or to
# CPUs 0..THREADS-1, so that repeats compare on the same cores.
pinned() {
    local t=$1 cpus=0
    shift
    [ "$t" -ge 2 ] && cpus=0-$((t - 1))
    taskset -c "$cpus" env OMP_NUM_THREADS="$t" OMP_PROC_BIND=true "$@"
}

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
# warm-up steps), pinned.
timed_run() {
    pinned "$3" "$1" run "$PACKING" "$2" "$STEPS" "$3" 0 50 | cut -d, -f6
}

median() { sort -g | awk '{ a[NR] = $1 } END { print NR % 2 ? a[(NR + 1) / 2] : 0.5 * (a[NR / 2] + a[NR / 2 + 1]) }'; }
