#!/usr/bin/env bash
# Times the packaged FMU through its C ABI (benches/fmu_harness.c, dlopen of the shipped binary)
# against a dense 50x50 matrix-vector product measured in the same run, then one step of a plain
# numpy Newmark loop of the same model (benches/support/numpy_newmark_step.py), and how many
# times faster the FMU's steps are.
#   bash benches/fmu_harness.sh            (packages the FMU first)
#   bash benches/fmu_harness.sh REVISION   (also packages REVISION's FMU, in a temporary
#                                           worktree, and times both builds in turn, repetition
#                                           by repetition: a before/after that the machine's
#                                           changes of speed do not skew)
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
root="$PWD"
work="$(mktemp -d)"
cleanup() {
    if [ -d "$work/baseline-tree" ]; then git worktree remove --force "$work/baseline-tree"; fi
    rm -rf "$work"
}
trap cleanup EXIT
fmu="$(cargo run --release -q -p packaging | sed -n 's/^wrote //p' | tail -n 1)"
python3 -m zipfile -e "$fmu" "$work/fmu"
library="$work/fmu/binaries/linux64/SpineEjection.so"
if [ $# -ge 1 ]; then
    git worktree add --detach -q "$work/baseline-tree" "$1"
    # Its own target directory, kept between runs (the worktree's path changes every time).
    baseline_fmu="$(cd "$work/baseline-tree" && CARGO_TARGET_DIR="$root/target/baseline" \
        cargo run --release -q -p packaging | sed -n 's/^wrote //p' | tail -n 1)"
    python3 -m zipfile -e "$baseline_fmu" "$work/baseline"
    library="$library:$work/baseline/binaries/linux64/SpineEjection.so"
fi
gcc -O3 -march=native -o "$work/harness" benches/fmu_harness.c -ldl
# GUID, the input's and the solver's value references, then every Real output's (of those the
# baseline declares too, when there is one: both builds read the same outputs).
baseline_xml="$work/fmu/modelDescription.xml"
if [ $# -ge 1 ]; then baseline_xml="$work/baseline/modelDescription.xml"; fi
read -r -a args < <(python3 - "$work/fmu/modelDescription.xml" "$baseline_xml" <<'EOF'
import sys, xml.etree.ElementTree as ET
def real_outputs(path):
    variables = ET.parse(path).getroot().find("ModelVariables")
    return [v.get("valueReference") for v in variables
            if v.get("causality") == "output" and v.find("Real") is not None]
root = ET.parse(sys.argv[1]).getroot()
vr = {v.get("name"): v.get("valueReference") for v in root.find("ModelVariables")}
common = set(real_outputs(sys.argv[2]))
outputs = [r for r in real_outputs(sys.argv[1]) if r in common]
print(root.get("guid"), vr["seat_acceleration"], vr["solver"], *outputs)
EOF
)
if [ $# -ge 1 ]; then
    # The baseline's own GUID; the value references of the input, the solver and the outputs
    # are the same in both builds (they never change).
    baseline_guid="$(python3 -c 'import sys, xml.etree.ElementTree as ET
print(ET.parse(sys.argv[1]).getroot().get("guid"))' "$work/baseline/modelDescription.xml")"
    args[0]="${args[0]}:$baseline_guid"
fi
# The machine's speed drifts between measurements: the FMU and numpy are timed in turn for five
# rounds and each figure is its best over them, so that the ratio compares the two at the same
# (best) speed of the machine.
rounds=5
for round in $(seq "$rounds"); do
    "$work/harness" "$library" "${args[@]}" > "$work/fmu.$round"
    python3 benches/support/numpy_newmark_step.py > "$work/numpy.$round"
done
python3 - "$work" "$rounds" <<'EOF'
import sys
work, rounds = sys.argv[1], int(sys.argv[2])
runs = [open(f"{work}/fmu.{r}").read().splitlines() for r in range(1, rounds + 1)]
numpy = min(float(open(f"{work}/numpy.{r}").read()) for r in range(1, rounds + 1))
LABEL = 58  # the harness's label column
best, baseline = {}, {}
for lines in runs:
    for line in lines[1:-1]:
        label, numbers = line[:LABEL].strip(), line[LABEL:].split()
        best[label] = min(best.get(label, float("inf")), float(numbers[0]))
        if len(numbers) > 2:
            baseline[label] = min(baseline.get(label, float("inf")), float(numbers[2]))
product = next(iter(best.values()))
header = runs[0][0][:LABEL] + f"{'ns':>11} {'ratio':>8}"
if baseline:
    header += f" {'baseline':>10} {'/ base':>8}"
print(f"{header}   (best of {rounds} rounds)")
for label, ns in best.items():
    row = f"{label:{LABEL}s} {ns:10.1f} {ns / product:8.2f}"
    if baseline:
        row += f" {baseline[label]:10.1f} {ns / baseline[label]:8.2f}"
    print(row)
print(runs[0][-1])
print(f"{'numpy Newmark step (dense, same model)':{LABEL}s} {numpy:10.1f}")
for label, ns in best.items():
    what, found, _ = label.partition(": SetReal + DoStep + GetReal of every output")
    if found:
        print(f"{'numpy Newmark step / FMU ' + what + ' step with every output':{LABEL}s} "
              f"{numpy / ns:10.1f}x")
EOF
