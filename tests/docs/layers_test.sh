#!/usr/bin/env bash
# The include graph follows the CMake layers (docs/architecture.md §2): a file in a layer's
# folders includes project headers only from its own layer and the layers it links, directly or
# through them. Also every src/ and plugins/ folder with sources belongs to exactly one layer.
#   layers_test.sh <source dir> <name=dir,dir=link,link>...   (AHCSIM_LAYERS, from CMake)
set -euo pipefail
cd "$1"
shift
declare -A dirs_of links_of layer_of_dir
for spec in "$@"; do
  IFS='=' read -r name dirs links <<<"$spec"
  dirs_of[$name]=${dirs//,/ }
  links_of[$name]=${links//,/ }
  for d in ${dirs_of[$name]}; do
    [[ -z ${layer_of_dir[$d]:-} ]] || { echo "$d is in ${layer_of_dir[$d]} and $name"; exit 1; }
    layer_of_dir[$d]=$name
  done
done
status=0
for d in src/*/ plugins/*/; do
  d=${d%/}
  [[ -n ${layer_of_dir[$d]:-} ]] || { echo "$d belongs to no layer in CMakeLists.txt"; status=1; }
done
# Layers reachable from a layer through its links (itself included).
reachable() {
  local -A seen=()
  local stack=("$1") n
  while ((${#stack[@]})); do
    n=${stack[-1]}
    unset 'stack[-1]'
    [[ -n ${seen[$n]:-} ]] && continue
    seen[$n]=1
    for l in ${links_of[$n]:-}; do stack+=("$l"); done
  done
  echo "${!seen[@]}"
}
for name in "${!dirs_of[@]}"; do
  declare -A allowed=()
  for l in $(reachable "$name"); do
    for d in ${dirs_of[$l]}; do allowed[$d]=1; done
  done
  for d in ${dirs_of[$name]}; do
    while IFS=: read -r file _ include; do
      [[ $include =~ ^#include\ \"([^\"]*)\" ]] || continue
      target=${BASH_REMATCH[1]}
      case $target in
        plugins/*/*)
          rest=${target#plugins/}
          dir=plugins/${rest%%/*}
          ;;
        */*) dir=src/${target%%/*} ;;
        *) continue ;;
      esac
      [[ -z ${layer_of_dir[$dir]:-} || -n ${allowed[$dir]:-} ]] && continue
      echo "$file (layer $name) includes $target from ${layer_of_dir[$dir]}, a layer it does not link"
      status=1
    done < <(grep -rn -H '^#include "' "$d" --include='*.h' --include='*.cc')
  done
  unset allowed
done
exit $status
