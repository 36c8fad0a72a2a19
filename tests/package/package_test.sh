#!/usr/bin/env bash
# The installed package from outside the tree: `cmake --install` into a temporary prefix, then a
# small consumer project (tests/package/consumer) built against it with find_package(brdfsim)
# and again with pkg-config alone. Its results must equal `brdfsim eval` (golden for every
# 16-bit-input architecture, and the RTL for the paper's unit) on the same inputs; every
# installed header compiles on its own; nothing Verilated or SystemC is installed or needed.
# Usage: package_test.sh BUILD_DIR BRDFSIM WORKDIR
set -euo pipefail
build=$1 brdfsim=$2 dir=$3
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$dir" && mkdir -p "$dir"
prefix=$dir/prefix
cmake --install "$build" --prefix "$prefix" > "$dir/install.log"

if find "$prefix" | grep -iE 'verilat|systemc|/V[a-z_]*\.h$'; then
  echo "FAIL: Verilated or SystemC files installed"; exit 1
fi
for h in "$prefix"/include/brdf/*.hpp; do
  echo "#include <brdf/$(basename "$h")>" |
    c++ -std=c++17 -fsyntax-only -I"$prefix/include" -x c++ - ||
    { echo "FAIL: <brdf/$(basename "$h")> does not compile on its own"; exit 1; }
done

# 1. CMake: find_package(brdfsim), target brdfsim::model.
cmake -S "$here/consumer" -B "$dir/consumer-cmake" -DCMAKE_PREFIX_PATH="$prefix" \
  -DCMAKE_BUILD_TYPE=Release > "$dir/consumer-cmake.log"
cmake --build "$dir/consumer-cmake" > "$dir/consumer-build.log"
app_cmake=$dir/consumer-cmake/brdf_consumer
# 2. pkg-config alone.
app_pc=$dir/brdf_consumer_pc
# shellcheck disable=SC2046
c++ -O2 "$here/consumer/main.cpp" -o "$app_pc" \
  $(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs brdfsim)
echo "pkg-config --cflags --libs brdfsim:" \
  "$(PKG_CONFIG_PATH="$prefix/lib/pkgconfig" pkg-config --cflags --libs brdfsim)"

# Corners (cos 1.0, above it, 0, negative; n 0, 1, 1000, above) and 2000 pseudo-random codes.
in=$dir/in.txt
{
  printf '%s\n' "16384 1" "16384 1000" "32767 1023" "16385 0" "0 5" "-1 5" "-32768 1" \
    "8192 1001" "1 1" "16383 1000" "12000 64"
  awk 'BEGIN { srand(17); for (i = 0; i < 2000; i++)
               print int(rand() * 65536) - 32768, int(rand() * 1024) }'
} > "$in"

"$brdfsim" eval --engine rtl --input "$in" --output "$dir/paper_rtl.txt"
for app in "$app_cmake" "$app_pc"; do
  "$app" < "$in" > "$dir/out.txt"
  cmp "$dir/paper_rtl.txt" "$dir/out.txt"
  checked=0
  while read -r name width; do
    [ "$width" = 16 ] || continue  # brdfsim eval reads 16-bit codes only
    "$brdfsim" eval --arch "$name" --input "$in" --output "$dir/want.txt"
    "$app" "$name" < "$in" > "$dir/got.txt"
    cmp "$dir/want.txt" "$dir/got.txt"
    checked=$((checked + 1))
  done < <("$app" --list)
  total=$("$app" --list | wc -l)
  [ "$checked" -gt 1 ] || { echo "FAIL: only $checked architectures checked"; exit 1; }
done
echo "package_test: installed to $prefix; consumer built with CMake and with pkg-config;" \
  "$(wc -l < "$in") inputs bit-exact against brdfsim eval for brdf::eval (RTL) and" \
  "$checked of $total registry architectures (the other $((total - checked)) take 18-bit codes)"
