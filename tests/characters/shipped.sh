#!/usr/bin/env bash
# tests/characters/shipped.sh - the characters shipped in characters/ are
# what the generator makes and keep the blendshape contract:
#  - every character loads (iface-stylize -c reads the neutral mesh and the
#    five vowel shapes and checks their vertex counts);
#  - all eleven poses have the same vertices (count) and the same faces;
#  - triangle counts are the advertised ones, the paper's figures (woman
#    67,330, man 45,316, the stress variant 164,664, built but not written);
#  - each vowel moves the mouth measurably and the right way: A drops the jaw
#    most, I spreads the mouth's corners most, U pushes the lips forward most;
#    vowels leave the eyes alone and blink leaves the mouth alone;
#  - iface-mkchar is deterministic: regenerating gives byte-identical files.
set -u
top=$TESTS/..
mk=$BIN/iface-mkchar
[ -x "$mk" ] || { echo "no $mk"; exit 1; }
fail=0
bad() { echo "$*"; fail=1; }
poses="neutral a i u e o joy anger sorrow surprise blink"

keys=$TMP/keys
printf '# iface-keys 1\n# shapes A I U E O\n0.000 0 0 0 0 0 silB\n0.100 1 0 0 0 0 a\n0.200 0 0 0 0 0 silE\n' >"$keys"

# metric NEUTRAL TARGET: "drop wide fwd maxmove upper lower": the jaw's
# drop, the corners' spread, the lips' push, the largest move, the largest
# move above the eyes' middle (y > -0.1) and below the nose (y < -0.45)
metric() {
	paste -d' ' <(grep '^v ' "$1") <(grep '^v ' "$2") | awk '
	{ dx = $6 - $2; dy = $7 - $3; dz = $8 - $4; m = sqrt(dx*dx + dy*dy + dz*dz)
	  if (-dy > drop) drop = -dy
	  if ($2 > 0.05 && dx > wide) wide = dx
	  if ($2 < -0.05 && -dx > wide) wide = -dx
	  if (dz > fwd) fwd = dz
	  if (m > mx) mx = m
	  if ($3 > -0.1 && m > up) up = m
	  if ($3 < -0.45 && m > lo) lo = m }
	END { printf "%.4f %.4f %.4f %.4f %.4f %.4f\n", drop, wide, fwd, mx, up, lo }'
}

check_dir() {  # dir name triangles [quick]
	local d=$1 name=$2 want=$3 quick=${4:-}
	"$BIN/iface-stylize" --power 0 -c "$d" "$keys" >/dev/null || bad "$name: iface-stylize cannot load it"
	local nv nf
	nv=$(grep -c '^v ' "$d/neutral.obj")
	nf=$(grep -c '^f ' "$d/neutral.obj")
	[ "$nf" = "$want" ] || bad "$name: $nf triangles, expected $want"
	grep '^f ' "$d/neutral.obj" >"$TMP/faces"
	local p
	for p in $poses; do
		[ -f "$d/$p.obj" ] || { bad "$name: no $p.obj"; continue; }
		[ "$(grep -c '^v ' "$d/$p.obj")" = "$nv" ] || bad "$name: $p.obj has a different vertex count"
		grep '^f ' "$d/$p.obj" | cmp -s - "$TMP/faces" || bad "$name: $p.obj has different faces"
		grep -q "$p.obj" "$d/character.conf" || [ $p = neutral ] || bad "$name: character.conf does not list $p.obj"
	done
	for k in name camera light toon tones outline background shapes expressions cut power decay; do
		grep -q "^$k " "$d/character.conf" || bad "$name: character.conf lacks '$k'"
	done
	local mtl
	mtl=$(awk '$1 == "mtllib" { print $2; exit }' "$d/neutral.obj")
	[ -f "$d/$mtl" ] || bad "$name: no material library $mtl"
	echo "$name: $nf triangles, $nv vertices"
	[ -n "$quick" ] && return
	local drop wide fwd mx top bot
	declare -A D W F
	for p in a i u e o; do
		read -r drop wide fwd mx top bot < <(metric "$d/neutral.obj" "$d/$p.obj")
		D[$p]=$drop W[$p]=$wide F[$p]=$fwd
		awk -v m="$mx" 'BEGIN { exit !(m >= 0.02) }' || bad "$name: vowel $p moves nothing much ($mx)"
		awk -v t="$top" 'BEGIN { exit !(t < 0.002) }' || bad "$name: vowel $p moves the eyes or brows ($top)"
	done
	for p in i u e o; do
		awk -v a="${D[a]}" -v b="${D[$p]}" 'BEGIN { exit !(a > b) }' || bad "$name: $p opens the jaw more than A (${D[$p]} >= ${D[a]})"
	done
	for p in a u e o; do
		awk -v a="${W[i]}" -v b="${W[$p]}" 'BEGIN { exit !(a > b) }' || bad "$name: $p spreads the mouth more than I (${W[$p]} >= ${W[i]})"
	done
	for p in a i e o; do
		awk -v a="${F[u]}" -v b="${F[$p]}" 'BEGIN { exit !(a > b) }' || bad "$name: $p pushes the lips more than U (${F[$p]} >= ${F[u]})"
	done
	read -r drop wide fwd mx top bot < <(metric "$d/neutral.obj" "$d/blink.obj")
	awk -v b="$bot" 'BEGIN { exit !(b < 0.0005) }' || bad "$name: blink moves the mouth ($bot)"
	awk -v t="$top" 'BEGIN { exit !(t > 0.05) }' || bad "$name: blink does not close the eyes ($top)"
	echo "$name: jaw drop A=${D[a]} O=${D[o]} E=${D[e]}; spread I=${W[i]} E=${W[e]}; push U=${F[u]} O=${F[o]}"
}

for c in woman man; do
	check_dir "$top/characters/$c" "$c" "$(case $c in woman) echo 67330 ;; man) echo 45316 ;; esac)"
	"$mk" -q "$c" "$TMP/$c" || bad "$c: iface-mkchar failed"
	for f in "$top/characters/$c"/*.obj "$top/characters/$c"/*.mtl "$top/characters/$c/character.conf"; do
		cmp -s "$f" "$TMP/$c/${f##*/}" || bad "$c: ${f##*/} differs from what iface-mkchar makes (run make characters)"
	done
done
# the stress variant: built and checked in memory (writing it is make bench's job)
out=$("$mk" -n stress "$TMP/stress") || bad "stress: iface-mkchar failed"
case $out in "stress: 164664 triangles, "*" vertices, 11 poses -> (dry run)") ;; *) bad "stress: $out" ;; esac
echo "$out"
# bad usage: one line, exit 2
"$mk" nobody "$TMP/x" 2>"$TMP/err"; [ $? = 2 ] && [ "$(wc -l <"$TMP/err")" = 1 ] || bad "unknown name: not a one-line exit 2"
"$mk" woman /nonexistent/dir/x 2>"$TMP/err"; [ $? = 2 ] && [ "$(wc -l <"$TMP/err")" = 1 ] || bad "unwritable folder: not a one-line exit 2"
exit $fail
