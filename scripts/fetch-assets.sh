#!/usr/bin/env bash
# Fetches the Sweet Home 3D furniture catalogs into assets/sh3d/ (git-ignored):
#   assets/sh3d/debs/                the two Debian packages as downloaded
#   assets/sh3d/root/                their contents (dpkg -x)
#   assets/sh3d/default/             the default catalog, unzipped from sweethome3d.jar
#                                    (DefaultFurnitureCatalog.properties + models)
#   assets/sh3d/furniture/<library>/ each .sh3f library of sweethome3d-furniture, unzipped
# No Java is needed. Idempotent: what is already extracted is skipped.
# Usage: scripts/fetch-assets.sh [assets_dir]   (default: <repo>/assets)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
assets="${1:-$root/assets}"
sh3d="$assets/sh3d"
packages=(sweethome3d sweethome3d-furniture)

sudo=""
if [ "$(id -u)" -ne 0 ] && command -v sudo >/dev/null; then sudo="sudo"; fi

# beyond dpkg and apt-get: unzip, and strings (binutils, part of build-essential)
tools=()
command -v unzip >/dev/null || tools+=(unzip)
command -v strings >/dev/null || tools+=(binutils)
if [ ${#tools[@]} -gt 0 ]; then
  echo "fetch-assets: installing ${tools[*]}"
  $sudo apt-get update -q
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -q --no-install-recommends "${tools[@]}"
fi

# download one package's .deb unless present; a first failure retries after apt-get update
download() {
  local package="$1"
  if compgen -G "$sh3d/debs/${package}_*.deb" >/dev/null; then return; fi
  echo "fetch-assets: downloading $package"
  if ! (cd "$sh3d/debs" && apt-get download "$package"); then
    echo "fetch-assets: download failed; running apt-get update and retrying"
    $sudo apt-get update -q
    (cd "$sh3d/debs" && apt-get download "$package")
  fi
}

mkdir -p "$sh3d/debs" "$sh3d/root" "$sh3d/default" "$sh3d/furniture"
for package in "${packages[@]}"; do
  download "$package"
  marker="$sh3d/root/.$package.extracted"
  if [ ! -f "$marker" ]; then
    echo "fetch-assets: extracting $package"
    dpkg -x "$sh3d"/debs/"${package}"_*.deb "$sh3d/root"
    touch "$marker"
  fi
done

# the default catalog lives in the application jar: take only its furniture
jar="$sh3d/root/usr/share/sweethome3d/sweethome3d.jar"
[ -f "$jar" ] || { echo "fetch-assets: $jar missing after extraction" >&2; exit 1; }
if [ ! -f "$sh3d/default/.extracted" ]; then
  echo "fetch-assets: unzipping the default catalog from sweethome3d.jar"
  unzip -q -o "$jar" 'com/eteks/sweethome3d/io/DefaultFurnitureCatalog*.properties' \
    'com/eteks/sweethome3d/io/resources/*' -d "$sh3d/default"
  touch "$sh3d/default/.extracted"
fi

# each furniture library (.sh3f is a zip) into a folder named after it
count=0
for library in "$sh3d"/root/usr/share/sweethome3d/furniture/*.sh3f; do
  [ -f "$library" ] || continue
  name="$(basename "$library" .sh3f)"
  target="$sh3d/furniture/$name"
  count=$((count + 1))
  if [ -f "$target/.extracted" ]; then continue; fi
  echo "fetch-assets: unzipping $name.sh3f"
  mkdir -p "$target"
  unzip -q -o "$library" -d "$target"
  touch "$target/.extracted"
done
[ "$count" -gt 0 ] || { echo "fetch-assets: no .sh3f libraries found" >&2; exit 1; }

# The default catalog's OBJ files name materials (usemtl white, flblonde, ...)
# without a mtllib: Sweet Home 3D takes them from Java 3D's default material
# library, a string constant inside its OBJLoader class. Write that library out
# as default_materials.mtl and point every such OBJ at it, so that any OBJ
# reader (assimp) gets the colours.
resources="$sh3d/default/com/eteks/sweethome3d/io/resources"
mtl="$resources/default_materials.mtl"
if [ ! -s "$mtl" ]; then
  echo "fetch-assets: extracting the default materials from OBJLoader.class"
  loader="$(mktemp -d)"
  unzip -q -o "$jar" 'com/eteks/sweethome3d/j3d/OBJLoader.class' -d "$loader"
  strings -n 8 "$loader/com/eteks/sweethome3d/j3d/OBJLoader.class" | awk '
    /newmtl amber$/ && !on { on = 1; sub(/^.*newmtl/, "newmtl") }
    on { if ($0 ~ /^(newmtl|Ka|Kd|Ks|Ke|Ni|illum|Ns|d|Tr|Tf|sharpness) / || $0 == "") print; else exit }
  ' > "$mtl.tmp"
  rm -rf "$loader"
  [ "$(grep -c '^newmtl ' "$mtl.tmp")" -gt 100 ] || { echo "fetch-assets: default materials not found in OBJLoader.class" >&2; exit 1; }
  mv "$mtl.tmp" "$mtl"
fi
for obj in "$resources"/*.obj; do
  if ! grep -q '^mtllib' "$obj"; then
    sed -i '1i mtllib default_materials.mtl' "$obj"
  fi
done

# A few OBJ files hold "faces" of one or two vertices (points and lines, no
# surface), which assimp 5.2's OBJ importer mislabels so that its validation
# rejects the whole model. Drop those lines; the surfaces are untouched.
while IFS= read -r -d '' obj; do
  if awk '$1 == "f" && NF < 4 { found = 1; exit } END { exit !found }' "$obj"; then
    awk '!($1 == "f" && NF < 4)' "$obj" > "$obj.tmp" && mv "$obj.tmp" "$obj"
    echo "fetch-assets: dropped point and line faces from ${obj#"$sh3d"/}"
  fi
done < <(find "$sh3d/default" "$sh3d/furniture" -name '*.obj' -print0)

# Trailing blanks after a texture name in a .mtl file become part of the name
# for assimp ("Plain001.jpg<TAB><TAB>"): trim them.
while IFS= read -r -d '' mtl; do
  if grep -q '[[:blank:]]$' "$mtl"; then
    sed -i 's/[[:blank:]]*$//' "$mtl"
    echo "fetch-assets: trimmed trailing blanks in ${mtl#"$sh3d"/}"
  fi
done < <(find "$sh3d/default" "$sh3d/furniture" -name '*.mtl' -print0)

echo "fetch-assets: done: default catalog + $count libraries in $sh3d ($(du -sh "$sh3d" | cut -f1))"
