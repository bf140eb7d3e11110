# The design notes are the project's own: every file that cites a section
# of doc/design.md ('doc/design.md "Measuring"') names a heading that is
# there, and no file cites a design brief outside the repository
# (DESIGN.md).
set -u
cd "$TESTS/.."
[ -f doc/design.md ] || { echo "doc/design.md is missing"; exit 1; }
status=0
files=$(git ls-files 2>/dev/null) || files=$(find . -type f -not -path './build/*' -not -path './bin/*' -not -path './.git/*' | sed 's|^\./||')
while IFS= read -r hit; do
	[ -n "$hit" ] || continue
	where=${hit%%:doc/design.md*}
	section=${hit#*doc/design.md \"}
	section=${section%%\"*}
	grep -q "^##* $section\( (.*)\)\?\$" doc/design.md ||
		{ echo "$where: cites doc/design.md \"$section\", which has no such heading"; status=1; }
done < <(printf '%s\n' $files | grep -v '^tests/structure/design-refs.sh$' |
	xargs grep -Ho 'doc/design\.md "[^"]*"' 2>/dev/null | sed 's/^\([^:]*\):/\1:/')
bad=$(printf '%s\n' $files | grep -v '^tests/structure/design-refs.sh$' | xargs grep -ln 'DESIGN\.md' 2>/dev/null)
[ -z "$bad" ] || { echo "cites DESIGN.md, which is not in the repository (doc/design.md is): $bad"; status=1; }
exit $status
