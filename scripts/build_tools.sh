# Sourced by the scripts that configure a build folder: `buildTools DIR` sets the array build_tools to the
# cmake arguments they all share.
# - Ninja when it is installed and DIR is new (a folder keeps the generator it was made with): it starts
#   a target's objects as soon as their sources are ready, where the Makefiles wait for every library
#   the target links, and a build with nothing to do returns at once. NINJA_STATUS makes its lines
#   start with the same "[ 42%]" as make's, which setup.sh shows.
# - ccache as the compiler launcher when it is installed (never required): the same object built again,
#   in this folder or another of the same clone, is then a lookup. CCACHE_DISABLE=1 turns it off.
buildTools() {
  local dir=$1
  build_tools=()
  if [ ! -f "$dir/CMakeCache.txt" ] && command -v ninja >/dev/null; then
    build_tools+=(-G Ninja)
  fi
  if command -v ccache >/dev/null; then
    build_tools+=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache -DCMAKE_C_COMPILER_LAUNCHER=ccache)
  fi
  export NINJA_STATUS="${NINJA_STATUS:-[%p] }"
}
