#!/usr/bin/env bash
# Installs, from Debian's packages, everything meshtext needs on a fresh Debian 12 machine.
# Idempotent: when nothing is missing it runs no apt-get at all and finishes in well under a
# second. Run as root (or with sudo available).
set -euo pipefail

# Packages from Debian 12 itself. clang, libclang-rt-14-dev (libFuzzer and the ASan/UBSan
# runtimes of clang 14) and llvm (llvm-symbolizer, for sanitizer stack traces) serve the
# sanitize and fuzz presets; python3 writes the fuzz seed corpus (tests/fuzz/make_corpus.py);
# clang-tidy runs the function-size check (scripts/check-function-size.sh), clang-format the
# .clang-format of the root.
MAIN_PKGS=(
  cmake ninja-build g++ pkg-config
  libvulkan-dev vulkan-validationlayers vulkan-tools glslang-tools spirv-cross
  libglm-dev libglfw3-dev libtinygltf-dev nlohmann-json3-dev libstb-dev
  libfreetype-dev libharfbuzz-dev libharfbuzz-bin libfribidi-dev libunibreak-dev
  libcgal-dev libgmp-dev libmpfr-dev libtinyxml2-dev
  libgtest-dev libgmock-dev libpng-dev
  xvfb x11-apps librsvg2-bin breeze-icon-theme
  fonts-dejavu-core fonts-dejavu-extra fonts-liberation fonts-liberation2
  fonts-noto-core fonts-noto-cjk fonts-inter-variable
  clang libclang-rt-14-dev llvm python3 clang-tidy clang-format
)
# Packages taken from bookworm-backports: Mesa >= 25 (lavapipe with VK_EXT_mesh_shader;
# Debian 12's own Mesa 22.3 has none) and fonts that exist only there.
BACKPORTS_PKGS=(mesa-vulkan-drivers fonts-adobe-sourcesans3)
BACKPORTS_FILE=/etc/apt/sources.list.d/meshtext-bookworm-backports.sources
MIN_MESA=25

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi

installed() { dpkg-query -W -f='${Status}' "$1" 2>/dev/null | grep -q "install ok installed"; }
mesa_version() { dpkg-query -W -f='${Version}' mesa-vulkan-drivers 2>/dev/null | sed 's/^[0-9]*://' || true; }
backports_configured() { grep -rqs "bookworm-backports" /etc/apt/sources.list /etc/apt/sources.list.d/; }

missing_main=()
for p in "${MAIN_PKGS[@]}"; do installed "$p" || missing_main+=("$p"); done
missing_bpo=()
for p in "${BACKPORTS_PKGS[@]}"; do installed "$p" || missing_bpo+=("$p"); done
mesa_major=$(mesa_version | cut -d. -f1 || true)
if installed mesa-vulkan-drivers && [ "${mesa_major:-0}" -lt "$MIN_MESA" ]; then
  missing_bpo+=(mesa-vulkan-drivers)
fi

if [ ${#missing_main[@]} -eq 0 ] && [ ${#missing_bpo[@]} -eq 0 ] && backports_configured; then
  exit 0
fi

echo "setup: installing ${missing_main[*]} ${missing_bpo[*]}"
if ! backports_configured; then
  $SUDO tee "$BACKPORTS_FILE" >/dev/null <<'SRC'
Types: deb
URIs: http://deb.debian.org/debian
Suites: bookworm-backports
Components: main
Signed-By: /usr/share/keyrings/debian-archive-keyring.gpg
SRC
fi

export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
if [ ${#missing_main[@]} -gt 0 ]; then
  $SUDO apt-get install -y -qq --no-install-recommends "${missing_main[@]}"
fi
if [ ${#missing_bpo[@]} -gt 0 ]; then
  $SUDO apt-get install -y -qq --no-install-recommends -t bookworm-backports "${missing_bpo[@]}"
fi

mesa_major=$(mesa_version | cut -d. -f1 || true)
if [ "${mesa_major:-0}" -lt "$MIN_MESA" ]; then
  echo "setup: mesa-vulkan-drivers is $(mesa_version); meshtext needs Mesa >= $MIN_MESA (lavapipe with VK_EXT_mesh_shader) from bookworm-backports" >&2
  exit 1
fi
echo "setup: done (Mesa $(mesa_version))"
