# shellcheck shell=bash
# Shared by scripts/setup and scripts/check (sourced, not run).

NARROWGAP_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
NARROWGAP_JOBS="${NARROWGAP_JOBS:-2}"

log() { printf '==> %s\n' "$*"; }
# The comment block at the top of the running script, as its help.
usage() { awk 'NR > 1 && /^#/ { sub(/^# ?/, ""); print; next } NR > 1 { exit }' "$0"; }
die() { printf 'error: %s\n' "$*" >&2; exit 1; }

# The package names of scripts/packages.txt.
package_list() {
  sed -e 's/#.*//' "$NARROWGAP_ROOT/scripts/packages.txt" | awk 'NF { print $1 }'
}

# The listed packages that dpkg does not report as installed.
missing_packages() {
  local package
  for package in $(package_list); do
    if [ "$(dpkg-query -W -f='${Status}' "$package" 2>/dev/null)" != "install ok installed" ]; then
      echo "$package"
    fi
  done
}

# apt-get install of whatever is missing; nothing at all when every package is there.
install_packages() {
  command -v dpkg-query >/dev/null || die "dpkg-query not found: these scripts expect Debian 12"
  local missing
  missing="$(missing_packages | tr '\n' ' ')"
  if [ -z "${missing// /}" ]; then
    log "all $(package_list | wc -l) packages of scripts/packages.txt are installed"
    return 0
  fi
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || die "missing packages ($missing) and not root: run as root or install sudo"
    sudo=(sudo)
  fi
  log "installing: $missing"
  # No questions, no stdin: this runs unattended in CI.
  export DEBIAN_FRONTEND=noninteractive
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get update </dev/null
  # shellcheck disable=SC2086 # one word per package
  "${sudo[@]}" env DEBIAN_FRONTEND=noninteractive apt-get install -y --no-install-recommends $missing </dev/null
}

# configure <build dir> <cmake args>...
configure() {
  local build_dir="$1"
  shift
  log "configuring $build_dir"
  cmake -S "$NARROWGAP_ROOT" -B "$build_dir" -G Ninja "$@"
}

# build <build dir> [<target>...]: those targets, else everything.
build() {
  local build_dir="$1"
  shift
  local targets=()
  if [ $# -gt 0 ]; then targets=(--target "$@"); fi
  log "building ${*:-everything} in $build_dir with $NARROWGAP_JOBS jobs"
  cmake --build "$build_dir" -j "$NARROWGAP_JOBS" "${targets[@]}"
}

# configure_and_build <build dir> <cmake args>...: configures, then builds everything.
configure_and_build() {
  configure "$@"
  build "$1"
}
