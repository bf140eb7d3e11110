# The tuning page offers exactly the options of iface-visemes and
# iface-stylize that shape the mouth's motion (those that take MS, PCT or
# N): each setting of /api/config is an option of the program it names,
# and each such option of the two programs is a setting.  A new option in
# either program fails here until the page offers it (lib/booth/params.c).
. "$TESTS/boothd/boothd.bash"
boothd_start --size 160x90
[ "$(http GET /api/config)" = 200 ]
# "NAME PROGRAM" per setting, from the JSON
perl -MJSON::PP -e 'local $/; my $c = JSON::PP->new->decode(<STDIN>);
	print "$_->{name} $_->{program}\n" for @{ $c->{settings} }' <body | sort >offered
[ -s offered ]
for prog in iface-visemes iface-stylize; do
	"$BIN/$prog" --help | grep -oE -- '--[a-z][a-z-]* (MS|PCT|N)\b' | awk -v p=$prog '{ sub(/^--/, "", $1); print $1, p }'
done | sort -u >accepted
diff accepted offered || { echo "the tuning page's settings (right) and the programs' options (left) differ"; exit 1; }
