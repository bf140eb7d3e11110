# iface-align without -m, when the Julius model is not where it looks
# (IFACE_DATADIR pointing at an empty directory): it falls back to
# pocketsphinx-en-us's English model for a Japanese transcript, and its one
# warning says that the Japanese model is missing, where it looked and how
# to install it; naming the English model with -m gives the plain warning.
[ -n "$SHARED" ] || { echo "needs ../shared"; exit 77; }
[ -f /usr/share/pocketsphinx/model/en-us/en-us/mdef ] || { echo "needs pocketsphinx-en-us (scripts/setup)"; exit 77; }
set -e
mkdir -p "$TMP/empty"
wav=$SHARED/data/speech/ja/segkit-sample.wav
IFACE_DATADIR=$TMP/empty "$BIN/iface-align" --text "きょうはいいてんきだ" "$wav" >"$TMP/out" 2>"$TMP/err"
grep -q '^# model=en-us ' "$TMP/out"
grep -q "no Japanese model (acoustic-models/julius-segkit/hmmdefs_ptm_gid.binhmm in $TMP/empty; 'make models' installs it)" "$TMP/err"
[ "$(grep -c warning "$TMP/err")" = 1 ]
"$BIN/iface-align" -q -m /usr/share/pocketsphinx/model/en-us/en-us --text "きょうはいいてんきだ" "$wav" >"$TMP/out" 2>"$TMP/err"
grep -q 'aligning Japanese with the English model' "$TMP/err"
! grep -q 'no Japanese model' "$TMP/err"
