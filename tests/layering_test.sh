#!/usr/bin/env bash
# The house's layering, checked on the includes (docs: algo/core/README.md,
# docs/design/README.md, "Where things live"): algo/ is pure computation and knows no device,
# driver, board or app; drivers/ and board/ see only algo/core of algo/;
# drivers/ never reach up into board/ or app/, board/ never into app/; and no
# command-line flag is named in algo/ (algo says what is wrong, the app which
# flag fixes it).
set -u
root=${1:?usage: layering_test.sh SOURCE_DIR}
cd "$root" || exit 2
fail=0
violations() {  # $1: folder, $2: forbidden include pattern, $3: what it means
  local hits
  hits=$(grep -rnE --include='*.cpp' --include='*.hpp' "^#include \"($2)" "$1" || true)
  if [ -n "$hits" ]; then
    printf '%s\n%s\n\n' "$3:" "$hits"
    fail=1
  fi
}
violations algo 'app/|drivers/|board/' "algo/ includes app/, drivers/ or board/"
violations drivers 'app/|board/' "drivers/ includes app/ or board/"
violations drivers 'algo/(image|segment|body|track|gait|pipeline)/' "drivers/ includes algo/ beyond algo/core"
violations board 'app/' "board/ includes app/"
violations board 'algo/(image|segment|body|track|gait|pipeline)/' "board/ includes algo/ beyond algo/core"
flags=$(grep -rnE --include='*.cpp' --include='*.hpp' '"[^"]*--[a-z][a-z-]+' algo | grep -vE '^\S+:[0-9]+:\s*//' || true)
if [ -n "$flags" ]; then
  printf 'a command-line flag named in algo/:\n%s\n\n' "$flags"
  fail=1
fi
[ $fail -eq 0 ] && echo "layering: 1 passed, 0 failed" || echo "layering: 0 passed, 1 failed"
exit $fail
