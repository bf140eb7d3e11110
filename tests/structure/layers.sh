#!/usr/bin/env bash
# The include direction of lib/: every module sits in a layer folder named in
# lib/LAYERS, and includes only headers of its own layer or of the layers
# that LAYERS lists for it (lower ones).  An include that points up, sideways
# into an unlisted layer, or at a header that does not exist fails here with
# FILE:LINE.
set -u
cd "$TESTS/.."
declare -A allowed
while IFS= read -r line; do
	case $line in '#'* | '') continue ;; esac
	layer=${line%%:*}
	allowed[$layer]=" $layer ${line#*:} "
done < lib/LAYERS
bad=0
for f in lib/*; do
	[ -d "$f" ] && continue
	[ "$f" = lib/LAYERS ] && continue
	echo "$f: a module outside the layer folders of lib/LAYERS"; bad=1
done
for dir in lib/*/; do
	layer=$(basename "$dir")
	if [ -z "${allowed[$layer]+x}" ]; then echo "lib/$layer: a folder that lib/LAYERS does not name"; bad=1; continue; fi
	for f in "$dir"*.c "$dir"*.h "$dir"*.cpp; do
		[ -e "$f" ] || continue
		while IFS=: read -r n inc; do
			inc=${inc#*\"}; inc=${inc%\"*}
			to=${inc%%/*}
			if [ "$to" = "$inc" ]; then echo "$f:$n: #include \"$inc\" does not name its layer"; bad=1; continue; fi
			if [ ! -f "lib/$inc" ]; then echo "$f:$n: #include \"$inc\": no such header in lib/"; bad=1; continue; fi
			case ${allowed[$layer]} in
			*" $to "*) ;;
			*) echo "$f:$n: layer $layer includes $inc (lib/LAYERS lets $layer include only:${allowed[$layer]})"; bad=1 ;;
			esac
		done < <(grep -n '^[[:space:]]*#[[:space:]]*include[[:space:]]*"' "$f")
	done
done
[ $bad = 0 ] && echo "lib/: every include points down (lib/LAYERS)"
exit $bad
