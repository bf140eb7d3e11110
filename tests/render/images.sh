# images.sh - golden images of the "face" fixture (neutral, the vowel A at
# weight 1, an expression), compared with a tolerance by OpenImageIO's
# idiff; plus the other image outputs (sequence, EXR/TIFF/JPEG, alpha).
# IFACE_REGEN=1 rewrites the golden images (look at them before committing).
set -u
command -v idiff >/dev/null || { echo "idiff (openimageio-tools) is not installed"; exit 77; }
R="$BIN/iface-render -q -c $TESTS/fixtures/face --size 160x120"
K=$TESTS/render/face.keys
G=$TESTS/render/golden
status=0
golden() {  # name, render options...
	local name=$1; shift
	$R -o "$TMP/$name.png" "$@" <"$K" || { echo "render $name failed"; status=1; return; }
	if [ "${IFACE_REGEN:-0}" = 1 ]; then cp "$TMP/$name.png" "$G/$name.png"; return; fi
	# llvmpipe on another CPU may round a few edge pixels differently
	if ! idiff -q -fail 0.08 -failpercent 1.5 -warn 1 "$G/$name.png" "$TMP/$name.png" >/dev/null 2>&1; then
		echo "FAIL $name differs from $G/$name.png"; status=1
	fi
}
golden neutral --start 0 --end 0
golden vowel-a --start 1 --end 1
golden joy --start 0 --end 0 --expression joy
# the vowel must change the picture well beyond the tolerance
if idiff -q -fail 0.08 -failpercent 1.5 "$G/neutral.png" "$G/vowel-a.png" >/dev/null 2>&1; then
	echo "FAIL neutral and vowel-a look the same"; status=1
fi

# a sequence: frames 0..30 for 0 <= t < 1 s at 30 fps
mkdir -p "$TMP/seq"
$R --size 32x24 --end 1 -o "$TMP/seq/%03d.png" <"$K" || status=1
n=$(ls "$TMP/seq" | wc -l)
[ "$n" = 30 ] && [ -f "$TMP/seq/000.png" ] && [ -f "$TMP/seq/029.png" ] || { echo "FAIL sequence: $n files"; ls "$TMP/seq" | head; status=1; }

# other formats; a transparent background keeps alpha 0 in the corner
for ext in exr tif jpg; do
	$R --size 32x24 --start 0 --end 0 --transparent -o "$TMP/one.$ext" <"$K" 2>/dev/null || { echo "FAIL .$ext"; status=1; }
	oiiotool --info "$TMP/one.$ext" >/dev/null || { echo "FAIL .$ext unreadable"; status=1; }
done
$R --size 32x24 --start 0 --end 0 --transparent -o "$TMP/alpha.png" <"$K"
corner=$(oiiotool "$TMP/alpha.png" --cut 1x1+0+0 --printstats 2>/dev/null | grep -m1 "Stats Avg" | awk "{print \$(NF-1)}")
centre=$(oiiotool "$TMP/alpha.png" --cut 1x1+16+12 --printstats 2>/dev/null | grep -m1 "Stats Avg" | awk "{print \$(NF-1)}")
case "$corner/$centre" in
0.000000*/1.000000*|0/1|0.0*/1.0*) ;;
*) echo "FAIL alpha: corner $corner, centre $centre"; status=1 ;;
esac
[ "$(oiiotool --info -v "$TMP/alpha.png" | grep -c 'channel list: R, G, B, A')" = 1 ] || { echo "FAIL alpha.png has no alpha"; status=1; }

# Y4M on stdout: header and frame size
$R --size 32x24 --end 0.1 -o - <"$K" >"$TMP/out.y4m" || status=1
head -c 9 "$TMP/out.y4m" | grep -q YUV4MPEG2 || { echo "FAIL y4m header"; status=1; }
size=$(stat -c %s "$TMP/out.y4m")
want=$(( $(head -n1 "$TMP/out.y4m" | wc -c) + 3 * (6 + 32 * 24 * 3 / 2) ))
[ "$size" = "$want" ] || { echo "FAIL y4m: $size bytes, expected $want"; status=1; }
ls "$TMP"/*.tmp.* 2>/dev/null && { echo "FAIL temporary files left"; status=1; }
exit $status
