#!/usr/bin/env bash
# The installed glint, and the .deb: `cmake --install` into a scratch prefix and `cpack -G DEB`
# (unpacked with dpkg-deb, not installed), each then rendering a bundled scene from outside the
# source and build trees, bit for bit as the build's binary does. Also: the package depends on
# the Debian libraries glint links; the manual page names every option `glint COMMAND --help`
# lists and renders without warnings; --version names the build.
# Usage: install_test.sh GLINT SOURCE_DIR WORK_DIR BUILD_DIR
set -uo pipefail
build=$4
source "$(dirname "$0")/cli_helpers.sh" "$@"
small=(--res 32x18 --spp 2 -q)

"$glint" render "$src/scenes/default.gltf" -o reference.png "${small[@]}" || fail "build render"

# Rendering from a folder and a copy of nothing but the install: no path into either tree.
renders_like_the_build() { # renders_like_the_build PREFIX LABEL
  local prefix=$1 label=$2
  mkdir -p "elsewhere_$label"
  (cd "elsewhere_$label" && env -i PATH=/usr/bin:/bin HOME="$PWD" "$prefix/bin/glint" render \
     "$prefix/share/glint/scenes/default.gltf" -o out.png "${small[@]}") ||
    { fail "$label: the installed glint did not render"; return; }
  cmp -s reference.png "elsewhere_$label/out.png" && pass ||
    fail "$label: the installed glint's image differs from the build's"
}

# 1. cmake --install.
cmake --install "$build" --prefix "$PWD/prefix" >install.log 2>&1 || fail "cmake --install: $(tail -3 install.log)"
for f in bin/glint share/man/man1/glint.1 share/glint/scenes/default.gltf \
         share/doc/glint/README.md share/doc/glint/docs/cli.md; do
  [ -e "prefix/$f" ] && pass || fail "not installed: $f"
done
[ ! -e prefix/bin/glint-microbench ] && pass || fail "glint-microbench installed without being asked"
mv prefix moved_prefix  # The install must not remember where it was put.
renders_like_the_build "$PWD/moved_prefix" install

# 2. The manual page: every option of every command, and no groff warnings.
page=$(sed 's/\\-/-/g' "$src/docs/glint.1")
for command in render info check merge bench; do
  for option in $("$glint" "$command" --help | grep -oE -- '--[a-z][a-z0-9-]+' | sort -u); do
    [ "$option" = --help ] && continue
    grep -qE -- "(^|[^a-z-])$option([^a-z-]|$)" <<<"$page" && pass ||
      fail "glint.1 does not describe $command $option"
  done
done
warnings=$(groff -man -Tutf8 -ww -z "$src/docs/glint.1" 2>&1)
[ -z "$warnings" ] && pass || fail "groff warns about glint.1: $warnings"

# 3. --version: the version, the commit, the instruction set, the OpenImageIO in use.
version=$("$glint" --version)
grep -qE '^glint [0-9]+\.[0-9]+\.[0-9]+$' <<<"$version" && pass || fail "--version: $version"
grep -qE '^commit ([0-9a-f]{12}(-modified)?|unknown)$' <<<"$version" && pass || fail "--version: $version"
grep -qE '^simd (AVX2\+FMA|SSE2)$' <<<"$version" && pass || fail "--version: $version"
grep -qE '^openimageio [0-9]+\.[0-9]+\.[0-9]+$' <<<"$version" && pass || fail "--version: $version"

# 4. The Debian package, unpacked.
if ! command -v dpkg-shlibdeps >/dev/null; then
  echo "SKIP: dpkg-shlibdeps (dpkg-dev) is not installed, so cpack cannot build the .deb"
  finish || exit 1
  exit 77
fi
cpack -G DEB --config "$build/CPackConfig.cmake" -B "$PWD/package" >cpack.log 2>&1 ||
  fail "cpack: $(tail -5 cpack.log)"
deb=$(ls package/*.deb 2>/dev/null | head -1)
if [ -n "$deb" ]; then
  depends=$(dpkg-deb -f "$deb" Depends)
  # Every library the binary itself needs (NEEDED, found where ldd finds it) comes from a
  # package the .deb depends on. Which ones depends on the build: a sanitizer build has tinygltf
  # compiled in, and needs libasan.
  names=$(tr ',' '\n' <<<"$depends" | awk '{print $1}')
  while read -r lib path; do
    pkg=$( (dpkg -S "$path" || dpkg -S "$(readlink -f "$path")") 2>/dev/null | head -1 | cut -d: -f1)
    [ -n "$pkg" ] || { fail "no Debian package holds $path"; continue; }
    grep -qxF "$pkg" <<<"$names" && pass ||
      fail "the package does not depend on $pkg (for $lib): $depends"
  done < <(join <(objdump -p "$glint" | awk '/NEEDED/ {print $2}' | sort) \
                 <(ldd "$glint" | awk '$2 == "=>" && $3 ~ /^\// {print $1, $3}' | sort))
  grep -q libopenimageio <<<"$depends" && pass || fail "the package does not depend on OpenImageIO"
  [ "$(dpkg-deb -f "$deb" Package)" = glint ] && pass || fail "package name"
  dpkg-deb -x "$deb" unpacked && pass || fail "dpkg-deb -x"
  [ -f unpacked/usr/share/man/man1/glint.1.gz ] || [ -f unpacked/usr/share/man/man1/glint.1 ] &&
    pass || fail "the package has no manual page"
  renders_like_the_build "$PWD/unpacked/usr" deb
else
  fail "cpack wrote no .deb"
fi
finish
