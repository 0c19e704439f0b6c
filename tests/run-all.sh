#!/usr/bin/env bash
# The project's whole test command, in named steps:
#
#   bash tests/run-all.sh                  every step, in the order below
#   bash tests/run-all.sh STEP [STEP...]   only those steps (the FMUs are packaged first when a
#                                          step needs them and SPINE_FMU/SPINE_FMU3 are unset)
#   bash tests/run-all.sh --list           the steps and what each runs
#
# Steps:
#   lint      cargo fmt --check; cargo clippy -D warnings on the workspace, and on the library
#             without default features (as the Python extension builds it); cargo doc with
#             warnings as errors
#   package   both FMUs (cargo run --release -p packaging), exported as SPINE_FMU, SPINE_FMU3
#   rust      cargo test --release --workspace (fmu-tests/ too: importers, header signatures,
#             the separation of the products); the library's unit tests again in a debug build
#   valgrind  the FMI ABI tests and a short run of the call-sequence fuzzer under valgrind's
#             leak checker
#   python    the Python package built into a virtual environment (target/venv, or SPINE_VENV),
#             a check that its extension module exports no fmi2*/fmi3* symbol, and pytest
#             (FMPy, Ecos, cofmupy and fmu-manipulation-toolbox against the FMUs; the package
#             against the CLI, on a two-worker Dask cluster too)
#
# Each step installs what it needs when it is missing, and nothing else: Debian packages with
# `apt-get install --no-upgrade` (as root; libclang-dev for bindgen, used by fmu-tests' `fmi`
# importer; valgrind; libtbb12 for Ecos), Python packages (tests/python/requirements.txt, and
# requirements-cofmupy.txt in a second one) into virtual environments only, never the system's
# site-packages. Whatever ran, the run ends
# by checking that no tracked file changed (`git status --porcelain` is empty). It stops at the
# first failure and never reads standard input.
set -euo pipefail
exec </dev/null
cd "$(dirname "${BASH_SOURCE[0]}")/.."

STEPS=(lint package rust valgrind python)

say() { printf '\n==> %s\n' "$*"; }
die() {
    echo "error: $*" >&2
    exit 1
}

usage() {
    echo "usage: bash tests/run-all.sh [--list | STEP...]; steps: ${STEPS[*]}"
}

list() {
    cat <<'EOF'
lint      cargo fmt --check, cargo clippy -D warnings (workspace; library without default features), cargo doc -D warnings
package   cargo run --release -p packaging: both FMUs, exported as SPINE_FMU and SPINE_FMU3
rust      cargo test --release --workspace; cargo test --lib (debug)
valgrind  FMI ABI tests and a short call-sequence fuzz under valgrind's leak checker
python    the Python package in a virtual environment, its exported symbols, pytest tests/python
EOF
}

# --- what the steps need -------------------------------------------------------------------
# Installs the Debian packages of "$@" that are not installed, without upgrading any that are.
need_debs() {
    local missing=() package
    for package in "$@"; do
        if ! dpkg-query -W -f='${Status}' "$package" 2>/dev/null | grep -q 'install ok installed'; then
            missing+=("$package")
        fi
    done
    [ "${#missing[@]}" -eq 0 ] && return 0
    if [ "$(id -u)" -ne 0 ] || ! command -v apt-get >/dev/null; then
        die "missing Debian packages: ${missing[*]}; install them (this is not root on Debian)"
    fi
    say "installing ${missing[*]}"
    export DEBIAN_FRONTEND=noninteractive
    if [ -z "${APT_UPDATED:-}" ]; then
        apt-get update -q
        APT_UPDATED=1
    fi
    apt-get install -y -q --no-upgrade --no-install-recommends "${missing[@]}"
}

# bindgen (fmi-sys, built for fmu-tests) needs libclang; LIBCLANG_PATH may name one instead.
need_libclang() {
    if [ -z "${LIBCLANG_PATH:-}" ]; then
        need_debs libclang-dev
    fi
}

VENV="${SPINE_VENV:-$PWD/target/venv}"

# The virtual environment with tests/python/requirements.txt; pip leaves what is satisfied.
need_venv() {
    if [ ! -x "$VENV/bin/python" ]; then
        if ! python3 -c 'import ensurepip' 2>/dev/null; then
            need_debs python3-venv
        fi
        say "creating the virtual environment $VENV"
        python3 -m venv "$VENV"
    fi
    say "installing what is missing of tests/python/requirements.txt into $VENV"
    "$VENV/bin/python" -m pip install -q --disable-pip-version-check -r tests/python/requirements.txt
}

# cofmupy in a virtual environment of its own (target/venv-cofmupy, or SPINE_COFMUPY_VENV): it
# pins an fmpy older than requirements.txt's. Its interpreter is exported as SPINE_COFMUPY_PYTHON
# for tests/python/test_cofmupy.py.
need_cofmupy_venv() {
    local venv="${SPINE_COFMUPY_VENV:-$PWD/target/venv-cofmupy}"
    if [ ! -x "$venv/bin/python" ]; then
        say "creating the virtual environment $venv"
        python3 -m venv "$venv"
    fi
    say "installing what is missing of tests/python/requirements-cofmupy.txt into $venv"
    "$venv/bin/python" -m pip install -q --disable-pip-version-check \
        -r tests/python/requirements-cofmupy.txt
    export SPINE_COFMUPY_PYTHON="$venv/bin/python"
}

# The FMUs: SPINE_FMU and SPINE_FMU3 when both are set, else packaged now.
need_fmus() {
    if [ -n "${SPINE_FMU:-}" ] && [ -n "${SPINE_FMU3:-}" ]; then
        return 0
    fi
    step_package
}

# --- the steps -------------------------------------------------------------------------------
step_lint() {
    need_libclang
    say "cargo fmt --all -- --check"
    cargo fmt --all -- --check
    say "cargo clippy --workspace --all-targets -- -D warnings"
    cargo clippy --workspace --all-targets -- -D warnings
    say "cargo clippy -p spine-ejection --lib --no-default-features -- -D warnings (the Python extension's build)"
    cargo clippy -p spine-ejection --lib --no-default-features -- -D warnings
    say "RUSTDOCFLAGS=\"-D warnings\" cargo doc --workspace --no-deps"
    RUSTDOCFLAGS="-D warnings" cargo doc --workspace --no-deps
}

step_package() {
    say "cargo run --release -p packaging"
    local log
    log="$(mktemp)"
    cargo run --release -p packaging | tee "$log"
    # One `wrote` line per FMU, the FMI 2.0 one last.
    SPINE_FMU="$(sed -n 's/^wrote //p' "$log" | tail -n 1)"
    SPINE_FMU3="$(sed -n 's/^wrote //p' "$log" | grep -- '-fmi3\.fmu$' || true)"
    rm -f "$log"
    if [ ! -f "$SPINE_FMU" ] || [ ! -f "$SPINE_FMU3" ]; then
        die "packaging did not report the two FMUs it wrote"
    fi
    export SPINE_FMU SPINE_FMU3
}

step_rust() {
    need_libclang
    need_fmus
    say "cargo test --release --workspace"
    cargo test --release --workspace
    say "cargo test --lib (debug: overflow checks and debug assertions on)"
    cargo test --lib
}

step_valgrind() {
    if ! command -v valgrind >/dev/null; then
        need_debs valgrind
    fi
    say "FMI ABI tests under valgrind: no leak, no invalid access across instantiate/free, states, reset"
    CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="valgrind --quiet --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=99" \
        cargo test --release --test fmi2_abi -- --test-threads=1

    say "call-sequence fuzzer (short run) under valgrind: no invalid access, no leak"
    # The fuzzer runs in a child process of the test binary: valgrind follows it. The per-call
    # watchdog is widened for valgrind's slowdown; "possibly lost" blocks are the test harness's.
    SPINE_FUZZ_CALLS=2000 SPINE_FUZZ_CALL_SECONDS=60 \
    CARGO_TARGET_X86_64_UNKNOWN_LINUX_GNU_RUNNER="valgrind --quiet --trace-children=yes --show-possibly-lost=no --leak-check=full --errors-for-leak-kinds=definite,indirect --error-exitcode=99" \
        cargo test --release --test fmi_fuzz -- --test-threads=1 --exact random_call_sequences
}

step_python() {
    need_debs libtbb12 binutils
    need_venv
    need_cofmupy_venv
    need_fmus
    say "pip install . into $VENV (the Python package spine_ejection, built by maturin)"
    # Built in the workspace's target directory, so the core and its dependencies compiled by
    # other steps are reused where their features agree.
    # The build backend (maturin) runs as a command: the venv's bin directory goes on PATH.
    PATH="$VENV/bin:$PATH" CARGO_TARGET_DIR="${CARGO_TARGET_DIR:-$PWD/target}" \
        "$VENV/bin/python" -m pip install -q --disable-pip-version-check --no-build-isolation .

    say "the extension module exports no fmi2*/fmi3* symbol"
    local module count
    module="$("$VENV/bin/python" -c 'import spine_ejection._native as m; print(m.__file__)')"
    count="$(nm -D --defined-only "$module" | grep -c ' fmi[23]' || true)"
    if [ "$count" -ne 0 ]; then
        nm -D --defined-only "$module" | grep ' fmi[23]' | head >&2
        die "$module exports $count FMI symbols; it must export none"
    fi
    echo "$module: 0 FMI symbols"

    say "pytest -q tests/python (FMUs: $SPINE_FMU, $SPINE_FMU3)"
    # The tests run the CLI and maturin-built module; the venv's commands come first.
    PATH="$VENV/bin:$PATH" "$VENV/bin/python" -m pytest -q tests/python
}

# --- which steps -----------------------------------------------------------------------------
selected=()
for argument in "$@"; do
    case "$argument" in
    --list)
        list
        exit 0
        ;;
    -h | --help)
        usage
        list
        exit 0
        ;;
    *)
        if [[ " ${STEPS[*]} " != *" $argument "* ]]; then
            usage >&2
            die "unknown step '$argument'"
        fi
        selected+=("$argument")
        ;;
    esac
done
[ "${#selected[@]}" -eq 0 ] && selected=("${STEPS[@]}")

# The working tree before: a step that changes a tracked file (or leaves an untracked one that
# .gitignore does not cover) fails the run. On a clean clone, as in CI, this is the check that
# `git status --porcelain` is empty at the end.
tree_state() {
    git status --porcelain
    git diff HEAD | sha256sum
}
before="$(tree_state)"

for name in "${selected[@]}"; do
    "step_$name"
done

say "no tracked file changed (git status --porcelain)"
if [ "$(tree_state)" != "$before" ]; then
    echo "git status --porcelain now:" >&2
    git status --porcelain >&2
    git diff --stat HEAD >&2 || true
    die "the run changed the working tree"
fi
echo "ok: ${selected[*]}"
