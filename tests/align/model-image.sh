# Compiled model images (iface-mkmodel, lib/asr/hmmimage.h): the image
# beside a model aligns exactly as the model and its logicalTri parsed (the
# triphone and the monophone model), --check passes on a fresh image; and
# bad images are refused with one line and exit 2, nothing on stdout:
# truncated, a byte changed in the gaussians or in the table, an image of
# another model beside the one named, a source changed since it was
# compiled (a touched but unchanged source is still accepted), --hmmlist
# with an image.  A transcript whose context the list lacks is aligned with
# the stand-in the warning names.  Uses the tree's own models.
set -e
models=$TESTS/../acoustic-models/julius-segkit
wav=$TESTS/align/short.wav
[ -n "$SHARED" ] && wav=$SHARED/data/speech/ja/segkit-sample.wav
ph='ky o: w a | i i t e N k i d a'
m=$TMP/m
mkdir -p "$m"
cp "$models/hmmdefs_ptm_gid.binhmm" "$models/hmmdefs_monof_mix16_gid.binhmm" "$models/logicalTri" "$m/"
for x in ptm_gid monof_mix16_gid; do
	"$BIN/iface-mkmodel" "$m/hmmdefs_$x.binhmm"
	[ -s "$m/hmmdefs_$x.ifhmm" ]
	"$BIN/iface-align" -q -p "$ph" -m "$m/hmmdefs_$x.binhmm" "$wav" >"$TMP/image-$x"
	list=()
	[ $x = ptm_gid ] && list=(--hmmlist "$m/logicalTri")   # a list named: the sources are parsed
	"$BIN/iface-align" -q -p "$ph" -m "$m/hmmdefs_$x.binhmm" "${list[@]}" "$wav" >"$TMP/parsed-$x"
	mv "$m/hmmdefs_$x.ifhmm" "$m/$x.ifhmm.saved"
	"$BIN/iface-align" -q -p "$ph" -m "$m/hmmdefs_$x.binhmm" "$wav" >"$TMP/noimage-$x"
	mv "$m/$x.ifhmm.saved" "$m/hmmdefs_$x.ifhmm"
	cmp "$TMP/image-$x" "$TMP/parsed-$x"
	cmp "$TMP/image-$x" "$TMP/noimage-$x"
	"$BIN/iface-align" --info -m "$m/hmmdefs_$x.ifhmm" >"$TMP/info-image"
	"$BIN/iface-align" --info -m "$m/hmmdefs_$x.binhmm" "${list[@]}" >"$TMP/info-parsed"
	diff <(tail -n +2 "$TMP/info-image") <(tail -n +2 "$TMP/info-parsed")
done
"$BIN/iface-mkmodel" --check "$m/hmmdefs_ptm_gid.ifhmm" "$m/hmmdefs_monof_mix16_gid.ifhmm"

. "$TESTS/align/refused.bash"
img=$m/hmmdefs_ptm_gid.ifhmm
size=$(stat -c %s "$img")
# truncated, at the end and in the header
for n in $((size - 100)) $((size / 2)) 100 7; do
	head -c $n "$img" >"$TMP/bad.ifhmm"
	refused 'corrupt or truncated model image\|not an acoustic model' "$BIN/iface-align" -p "$ph" -m "$TMP/bad.ifhmm" "$wav"
done
# one byte changed: in the gaussians (near the start) and in the table (near the end)
for at in 5000 $((size - 3000)); do
	cp "$img" "$TMP/bad.ifhmm"
	printf '\x5a' | dd of="$TMP/bad.ifhmm" bs=1 seek=$at conv=notrunc status=none
	refused 'corrupt or truncated model image' "$BIN/iface-align" -p "$ph" -m "$TMP/bad.ifhmm" "$wav"
done
refused 'corrupt or truncated model image' "$BIN/iface-mkmodel" --check "$TMP/bad.ifhmm"
# another model's image beside the model named
cp "$img" "$m/ptm.saved"
cp "$m/hmmdefs_monof_mix16_gid.ifhmm" "$img"
refused 'compiled from another model (hmmdefs_monof_mix16_gid.binhmm), not' "$BIN/iface-align" -p "$ph" -m "$m/hmmdefs_ptm_gid.binhmm" "$wav"
cp "$m/ptm.saved" "$img"
# a source changed after compiling: the list (and --check says so too)
cp "$m/logicalTri" "$m/logicalTri.saved"
echo "a-a+a a" >>"$m/logicalTri"
refused 'compiled from another logical list than' "$BIN/iface-align" -p "$ph" -m "$m/hmmdefs_ptm_gid.binhmm" "$wav"
refused 'compiled from another logical list than' "$BIN/iface-align" -p "$ph" -m "$img" "$wav"
refused 'compiled from another logical list than' "$BIN/iface-mkmodel" --check "$img"
cp -p "$m/logicalTri.saved" "$m/logicalTri"
# touched, not changed: accepted (hashed)
touch "$m/hmmdefs_ptm_gid.binhmm" "$m/logicalTri"
"$BIN/iface-align" -q -p "$ph" -m "$m/hmmdefs_ptm_gid.binhmm" "$wav" | cmp - "$TMP/image-ptm_gid"
"$BIN/iface-mkmodel" --check "$img"
# usage
refused 'has its logical list in it' "$BIN/iface-align" -p "$ph" -m "$img" --hmmlist "$m/logicalTri" "$wav"
refused 'is a model image already' "$BIN/iface-mkmodel" "$img"
refused 'needs an IMAGE' "$BIN/iface-mkmodel" --check

# a context that logicalTri lacks (ky+ky, ky-ky+ky): aligned with ky, said once
"$BIN/iface-align" -p "ky ky ky o: w a | i i t e N k i d a" -m "$m/hmmdefs_ptm_gid.binhmm" "$wav" >"$TMP/out" 2>"$TMP/err"
[ "$(grep -vc '^#' "$TMP/out")" -ge 15 ]
grep -q "3 phones in a context that hmmdefs_ptm_gid.binhmm does not list (first ky+ky): aligned with the nearest it has (ky;" "$TMP/err"
"$BIN/iface-align" -p "ky ky ky o: w a" -m "$m/hmmdefs_monof_mix16_gid.binhmm" "$wav" 2>&1 >/dev/null | { ! grep -q 'does not list'; }
