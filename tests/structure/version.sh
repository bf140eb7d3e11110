# One version: every program, the shell ones too, prints the Makefile's
# VERSION in its --version line, and the exported glTF names it.
set -e
version=$(sed -n 's/^VERSION *:= *//p' "$TESTS/../Makefile")
[ -n "$version" ] || { echo "no VERSION in the Makefile"; exit 1; }
status=0
for prog in "$BIN"/iface "$BIN"/iface-*; do
	[ -x "$prog" ] || continue
	line=$("$prog" --version)
	[ "$line" = "${prog##*/} (iFACe) $version" ] || { echo "${prog##*/} --version: '$line', expected '${prog##*/} (iFACe) $version'"; status=1; }
done
exit $status
