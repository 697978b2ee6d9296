# Sourced by run.sh and test.sh: makes sure the Debian packages porefrac needs are present.
# As root it installs what is missing; otherwise it prints the one apt-get line to run.
PF_PACKAGES="cmake g++ make liblcm-dev liblcm-bin libeigen3-dev libhdf5-dev libgtest-dev \
libtomlplusplus-dev libcgal-dev iproute2 util-linux python3 python3-h5py python3-matplotlib \
python3-networkx python3-scipy parallel"

pf_ensure_deps() {
  local missing=() p
  for p in $PF_PACKAGES; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  [ ${#missing[@]} -eq 0 ] && return 0
  if [ "$(id -u)" -eq 0 ]; then
    echo "porefrac: installing ${missing[*]}" >&2
    DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" >/dev/null ||
      { apt-get update -q >/dev/null && DEBIAN_FRONTEND=noninteractive apt-get install -y -q "${missing[@]}" >/dev/null; } ||
      { echo "porefrac: apt-get install failed" >&2; return 1; }
  else
    echo "porefrac: missing packages; run as root:" >&2
    echo "  apt-get install -y ${missing[*]}" >&2
    return 1
  fi
}

# What every launch script starts with: the packages, then an up-to-date build.
pf_prepare() { pf_ensure_deps && pf_build; }

# Configures (once) and builds into $PF_BUILD; quiet unless something fails.
pf_build() {
  local log="$PF_BUILD/build.log"
  mkdir -p "$PF_BUILD"
  if [ ! -f "$PF_BUILD/CMakeCache.txt" ]; then
    cmake -S "$PF_ROOT" -B "$PF_BUILD" -DCMAKE_BUILD_TYPE=Release >"$log" 2>&1 ||
      { cat "$log" >&2; echo "porefrac: cmake configure failed" >&2; return 1; }
  fi
  cmake --build "$PF_BUILD" -j "$(nproc)" >"$log" 2>&1 ||
    { tail -40 "$log" >&2; echo "porefrac: build failed (full log: $log)" >&2; return 1; }
}
