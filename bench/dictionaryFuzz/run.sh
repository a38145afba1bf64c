#!/usr/bin/env bash
# Fuzzes the dictionary parser with libFuzzer for a bounded time and writes the figures
# (executions, coverage, crashes) to results/dictionaryFuzz.txt.
#   bench/dictionaryFuzz/run.sh [SECONDS]     default 300
# Builds bench/dictionaryFuzz/FuzzDictionaryParser.cpp with clang in build-fuzz/ (needs
# Debian's clang and libclang-rt-14-dev, which holds libFuzzer); seeds the corpus with every
# dictionary of tutorials/*/*/system and constant. A crash or hang leaves its input in
# build-fuzz/dictionaryFuzz/artifacts/ and makes this script exit 1.
set -euo pipefail
here=$(cd "${0%/*}" && pwd)
top=$(cd "$here/../.." && pwd)
seconds=${1:-300}
buildDir=$top/build-fuzz
work=$buildDir/dictionaryFuzz

command -v clang++ >/dev/null 2>&1 ||
    { echo "run.sh: needs clang: apt-get install clang libclang-rt-14-dev" >&2; exit 1; }
runtime=$(clang++ --print-runtime-dir)
ls "$runtime"/libclang_rt.fuzzer-*.a >/dev/null 2>&1 ||
    { echo "run.sh: clang has no libFuzzer in $runtime: apt-get install libclang-rt-$(clang++ -dumpversion | cut -d. -f1)-dev" >&2; exit 1; }

launcher=()
command -v ccache >/dev/null 2>&1 && launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
cmake -S "$top" -B "$buildDir" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release \
    -DSPHERULE_FUZZ=ON -DSPHERULE_BUILD_TESTS=OFF -DSPHERULE_BUILD_BENCH=OFF "${launcher[@]}" >/dev/null
cmake --build "$buildDir" --target fuzz_dictionaryParser -j "${SPHERULE_JOBS:-2}"

# Seeds: each tutorial dictionary under a name that says where it came from. The corpus
# directory is kept between runs, so a rerun continues from what was found.
mkdir -p "$work/seeds" "$work/corpus" "$work/artifacts"
for file in "$top"/tutorials/*/*/system/* "$top"/tutorials/*/*/constant/*; do
    [ -f "$file" ] || continue
    relative=${file#"$top/tutorials/"}
    cp "$file" "$work/seeds/${relative//\//_}"
done
seedCount=$(ls "$work/seeds" | wc -l)
largest=$(wc -c "$work"/seeds/* | sort -n | tail -2 | head -1 | awk '{print $1}')
# Four times the largest tutorial dictionary: room for mutations, short enough to stay fast.
maxLen=$((4 * largest))

log=$work/fuzz.log
set +e
"$buildDir/bin/fuzz_dictionaryParser" "$work/corpus" "$work/seeds" \
    -max_total_time="$seconds" -max_len="$maxLen" -timeout=10 -rss_limit_mb=2048 \
    -artifact_prefix="$work/artifacts/" -print_final_stats=1 > "$log" 2>&1
status=$?
set -e

# "#123456 DONE cov: 1234 ft: 5678 corp: ..." is libFuzzer's last status line.
last=$(grep -E '^#[0-9]+' "$log" | tail -1)
executions=$(awk '/stat::number_of_executed_units:/ {print $2}' "$log")
speed=$(awk '/stat::average_exec_per_sec:/ {print $2}' "$log")
findings=$(ls "$work/artifacts" | wc -l)
mkdir -p "$here/results"
{
    echo "Dictionary parser fuzzing (bench/dictionaryFuzz/run.sh $seconds), $(date -u +%Y-%m-%d)"
    echo "clang $(clang++ -dumpversion), -fsanitize=fuzzer,address,undefined, -max_len=$maxLen, -timeout=10 s"
    echo "seeds: $seedCount tutorial dictionaries (largest $largest bytes)"
    echo "time: $seconds s, one process"
    echo "executions: ${executions:-?} (${speed:-?}/s)"
    echo "last status: $last"
    echo "crashes, hangs, leaks: $findings (libFuzzer exit $status)"
} | tee "$here/results/dictionaryFuzz.txt"
[ "$status" -eq 0 ] && [ "$findings" -eq 0 ]
