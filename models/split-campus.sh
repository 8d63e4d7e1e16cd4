#!/usr/bin/env bash
# Splits fe-campus-dev (../shared/data/images/fe-campus-dev) in two halves with symbolic links,
# so one half can train a model and the other score it: no photo is copied into the repo.
#   models/split-campus.sh SHARED_DATA_DIR OUT_DIR
# OUT_DIR/a holds the odd-numbered images of the sorted listing (1st, 3rd, ...), OUT_DIR/b the
# even-numbered ones; each half has images/, labels/ and negatives/ (the negatives split alike).
set -euo pipefail
data=${1:?usage: models/split-campus.sh SHARED_DATA_DIR OUT_DIR}
out=${2:?usage: models/split-campus.sh SHARED_DATA_DIR OUT_DIR}
src="$(cd "$data/images/fe-campus-dev" && pwd)"
rm -rf "$out/a" "$out/b"
for half in a b; do mkdir -p "$out/$half/images" "$out/$half/labels" "$out/$half/negatives"; done
i=0
for image in $(ls "$src/images" | sort); do
  half=$([ $((i % 2)) -eq 0 ] && echo a || echo b)
  ln -s "$src/images/$image" "$out/$half/images/$image"
  label="${image%.*}.txt"
  [ -f "$src/labels/$label" ] && ln -s "$src/labels/$label" "$out/$half/labels/$label"
  i=$((i + 1))
done
i=0
for image in $(ls "$src/negatives" | sort); do
  half=$([ $((i % 2)) -eq 0 ] && echo a || echo b)
  ln -s "$src/negatives/$image" "$out/$half/negatives/$image"
  i=$((i + 1))
done
for half in a b; do
  echo "$out/$half: $(ls "$out/$half/images" | wc -l) positives, $(ls "$out/$half/negatives" | wc -l) negatives"
done
