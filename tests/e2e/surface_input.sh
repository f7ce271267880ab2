# prismesh e2e — sourced by the OpenFOAM check scripts: turns SURFACE ("shape:ARGS" for a test
# body, or a .gz surface) into a plain surface file in $work, setting $surface to it.
# needs: $bin (prismesh), $work (a scratch directory), $surface.
if [[ $surface == shape:* ]]; then
  # shellcheck disable=SC2086
  "$bin" shape ${surface#shape:} --output "$work/body.stl"
  surface=$work/body.stl
elif [[ $surface == *.gz ]]; then
  base=$(basename "${surface%.gz}")
  zcat "$surface" > "$work/$base"
  surface=$work/$base
fi
