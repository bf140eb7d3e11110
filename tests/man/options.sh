# Every program has a man page, and the long options of its --help are
# exactly those of its man page's OPTIONS section.
set -e
status=0
for prog in "$BIN"/iface-*; do
	name=${prog##*/}
	page=$TESTS/../man/$name.1
	if [ ! -f "$page" ]; then echo "$name: no man page man/$name.1"; status=1; continue; fi
	help=$("$prog" --help | grep -o -- '--[a-z][a-z0-9-]*' | sort -u)
	man=$(sed -n '/^\.SH OPTIONS/,/^\.SH /p' "$page" | sed 's/\\-/-/g' | grep -o -- '--[a-z][a-z0-9-]*' | sort -u)
	if [ "$help" != "$man" ]; then
		echo "$name: --help and man page options differ:"
		diff <(echo "$help") <(echo "$man") | sed 's/^</  only in --help:/; s/^>/  only in the man page:/' | grep only
		status=1
	fi
	"$prog" --version | grep -q "(iFACe)" || { echo "$name: --version"; status=1; }
done
exit $status
