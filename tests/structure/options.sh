# One option-ID scheme across cmd/ (lib/util/cli.h): in each program's
# getopt_long table a character value is a short option its option string
# lists, and a long-only option has an OPT_ enumerator counted from
# CLI_OPT_LONG; so no long-only option is also a hidden short one.  The
# shared --help/--version (CLI_OPTIONS_END) need 'h' in the string.
set -u
status=0
for f in "$TESTS"/../cmd/*.c; do
	name=${f##*/}
	shorts=$(grep -o 'getopt_long(argc, argv, "[^"]*"' "$f" | sed 's/.*"\(.*\)"/\1/' | tr -d ':')
	[ -n "$shorts" ] || [ -z "$(grep -l 'struct option' "$f")" ] || { echo "$name: no getopt_long option string"; status=1; continue; }
	while read -r long letter; do
		case $shorts in
		*"$letter"*) ;;
		*) echo "$name: --$long returns '$letter', which is not in its option string \"$shorts\": give it an OPT_ enumerator from CLI_OPT_LONG"; status=1 ;;
		esac
	done < <(sed -n "s/.*{ \"\([a-z0-9-]*\)\", [a-z_]*_argument, 0, '\(.\)' }.*/\1 \2/p" "$f")
	if grep -q 'CLI_OPTIONS_END' "$f"; then
		case $shorts in *h*) ;; *) echo "$name: CLI_OPTIONS_END gives --help 'h', which is not in its option string \"$shorts\""; status=1 ;; esac
	fi
	other=$(grep -n 'enum { OPT_[A-Z_]* = ' "$f" | grep -v 'CLI_OPT_LONG')
	[ -z "$other" ] || { echo "$name:$other: count the OPT_ enumerators from CLI_OPT_LONG"; status=1; }
done
exit $status
