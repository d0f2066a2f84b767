#!/usr/bin/env bash
# The README's first command ends in `tutorials/cavity/Allrun`, run from the checkout's root with
# no FROUDE variable and no froude on the PATH: the tutorial must find build/release/bin/froude.
#   readme_tutorial_command.sh <directory holding the froude binaries> <scratch dir>
set -euo pipefail
bin=$1 work=$2
root=$(cd "$(dirname "$0")/../.." && pwd)
rm -rf "$work"
mkdir -p "$work/tutorials" "$work/scripts" "$work/build/release"
cp -r "$root/tutorials/cavity" "$work/tutorials/"
cp "$root/scripts/tutorial-functions" "$work/scripts/"
ln -s "$bin" "$work/build/release/bin"
cd "$work"
env -u FROUDE PATH=/usr/bin:/bin tutorials/cavity/Allrun
test -s tutorials/cavity/cavity.xdmf
