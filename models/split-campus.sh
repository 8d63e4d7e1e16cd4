#!/usr/bin/env bash
# Splits fe-campus-dev (../shared/data/images/fe-campus-dev) in two halves with symbolic links,
# so one half can train a model and the other score it: no photo is copied into the repo.
#   models/split-campus.sh SHARED_DATA_DIR OUT_DIR [alternate|halves]
# alternate (the default): OUT_DIR/a holds the odd-numbered images of the sorted listing (1st,
# 3rd, ...), OUT_DIR/b the even-numbered ones. halves: a holds the first half of the listing, b
# the second. The photos were taken in runs of a few shots of one extinguisher, so alternate
# puts shots of the same extinguisher in both halves and halves (almost) never does: halves is
# the harder, fairer test of a place the model has not seen. Each half has images/, labels/ and
# negatives/ (the negatives split alike).
set -euo pipefail
data=${1:?usage: models/split-campus.sh SHARED_DATA_DIR OUT_DIR}
out=${2:?usage: models/split-campus.sh SHARED_DATA_DIR OUT_DIR}
mode=${3:-alternate}
case "$mode" in alternate|halves) ;; *) echo "split-campus.sh: mode must be alternate or halves, got '$mode'" >&2; exit 2;; esac
# half INDEX COUNT: which half the INDEX-th (from 0) of COUNT sorted files goes to.
half() {
  if [ "$mode" = alternate ]; then [ $(($1 % 2)) -eq 0 ] && echo a || echo b
  else [ $(($1 * 2)) -lt "$2" ] && echo a || echo b; fi
}
src="$(cd "$data/images/fe-campus-dev" && pwd)"
rm -rf "$out/a" "$out/b"
for half in a b; do mkdir -p "$out/$half/images" "$out/$half/labels" "$out/$half/negatives"; done
i=0
count=$(ls "$src/images" | wc -l)
for image in $(ls "$src/images" | sort); do
  half=$(half $i $count)
  ln -s "$src/images/$image" "$out/$half/images/$image"
  label="${image%.*}.txt"
  [ -f "$src/labels/$label" ] && ln -s "$src/labels/$label" "$out/$half/labels/$label"
  i=$((i + 1))
done
i=0
count=$(ls "$src/negatives" | wc -l)
for image in $(ls "$src/negatives" | sort); do
  half=$(half $i $count)
  ln -s "$src/negatives/$image" "$out/$half/negatives/$image"
  i=$((i + 1))
done
for half in a b; do
  echo "$out/$half: $(ls "$out/$half/images" | wc -l) positives, $(ls "$out/$half/negatives" | wc -l) negatives"
done
