# Shared by the tools/fetch-*.sh scripts (sourced, not run): fetch a Debian package's files into
# the test-data cache, ${RAYKIT_TEST_DATA:-$HOME/.cache/raykit-test-data}.
#
# The contract every fetch script keeps: exit status 0 when the data is in the cache; 0 too,
# with a loud message, when it cannot be fetched (no apt-get, no network), so that the tests
# needing it skip with a warning instead of failing; RAYKIT_TEST_DATA_REQUIRED=1 makes that an
# error (exit 2). Needs apt-get and apt-cache (`apt-get update` runs only when the package is
# unknown and we are root), dpkg-deb and tar; no root otherwise (apt-get download works as any
# user). The caller sets fetch_name (for messages) and fetch_skip (what skips without the data).

fetch_cache=${RAYKIT_TEST_DATA:-${HOME:-/tmp}/.cache/raykit-test-data}

fetch_unavailable() {
  echo "$fetch_name: *** cannot fetch the data: $1 ***" >&2
  echo "$fetch_name: *** $fetch_skip ***" >&2
  if [ "${RAYKIT_TEST_DATA_REQUIRED:-0}" = 1 ]; then exit 2; fi
  exit 0
}

# fetch_package PACKAGE: downloads PACKAGE's .deb and unpacks it into $fetch_work/package; sets
# fetch_deb (the .deb's path) and fetch_version. $fetch_work is removed on exit.
fetch_package() {
  local package=$1
  for tool in apt-get apt-cache dpkg-deb tar; do
    command -v "$tool" >/dev/null 2>&1 || fetch_unavailable "$tool not found"
  done
  mkdir -p "$fetch_cache" || fetch_unavailable "cannot create $fetch_cache"
  fetch_work=$(mktemp -d "$fetch_cache/fetch.XXXXXX")
  trap 'rm -rf "$fetch_work"' EXIT
  if ! apt-cache show "$package" >/dev/null 2>&1; then
    if [ "$(id -u)" -eq 0 ]; then
      apt-get update -qq >/dev/null 2>&1 || fetch_unavailable "apt-get update failed"
    else
      fetch_unavailable "apt-get does not know $package (the package lists need apt-get update as root)"
    fi
  fi
  # apt-get download writes into the current directory; as root it warns that the _apt sandbox
  # user cannot write there, which is harmless.
  (cd "$fetch_work" && apt-get download -qq "$package" >"$fetch_work/download.log" 2>&1) ||
    fetch_unavailable "apt-get download $package failed: $(tail -n 1 "$fetch_work/download.log")"
  fetch_deb=$(ls "$fetch_work"/"$package"_*.deb 2>/dev/null | head -n 1)
  [ -n "$fetch_deb" ] || fetch_unavailable "no .deb after apt-get download"
  fetch_version=$(dpkg-deb -f "$fetch_deb" Version)
  dpkg-deb -x "$fetch_deb" "$fetch_work/package" || fetch_unavailable "dpkg-deb cannot unpack $fetch_deb"
}
