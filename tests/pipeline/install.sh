# make install into a temporary prefix: the installed programs find their
# shaders, tables and characters under PREFIX/share/iface with no source tree
# and no IFACE_DATADIR, a bare character name ("man") finds the installed
# character, and the character generator's sources are not installed.
set -e
san=
case $BIN in */build/san/bin) san=SAN=1 ;; esac
make -s -C "$TESTS/.." install PREFIX="$TMP/prefix" $san >"$TMP/make.log" 2>&1 || { cat "$TMP/make.log"; exit 1; }
P=$TMP/prefix
[ -f "$P/share/iface/characters/woman/character.conf" ]
[ -f "$P/share/iface/characters/visemes.table" ]
[ -f "$P/share/iface/shaders/toon.frag" ]
[ ! -e "$P/share/iface/characters/generator" ]
[ -f "$P/share/man/man1/iface-render.1" ]
unset IFACE_DATADIR
cd "$TMP"
"$P/bin/iface-visemes" "$TESTS/visemes/audacity.in" >visemes.out
cmp visemes.out "$TESTS/visemes/audacity.expected"
printf '# iface-keys 1\n# shapes A I U E O\n0 1 0 0 0 0 a\n0.1 0 0 0 0 1 o\n' >line.keys
"$P/bin/iface-stylize" --power 0 -c man line.keys >styled.keys
head -1 styled.keys | grep -qx '# iface-keys 1'
"$P/bin/iface-render" -q -c man --size 64x36 --end 0.1 -o - <styled.keys >frames.y4m
head -c 9 frames.y4m | grep -q '^YUV4MPEG2'
[ "$(grep -ao FRAME frames.y4m | wc -l)" -eq 3 ]
if "$P/bin/iface-render" -q -c nobody -o x.y4m <line.keys 2>err; then exit 1; fi
grep -q 'nobody: no such character folder (nor an installed character of that name)' err
[ ! -e x.y4m ]
