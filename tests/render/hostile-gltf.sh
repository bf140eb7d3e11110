# hostile-gltf.sh - glTF files that a broken or hostile exporter can make:
# iface-render refuses each with one line and exit 2, within seconds, and
# reads nothing outside the file's buffers.  Each is the fixture quad with
# one thing changed (perl's JSON::PP edits it):
#  - offsets, lengths and strides that are negative, fractional or huge
#    (2^63 wrapped the bounds check), a count of 1e15 (all memory);
#  - a sparse accessor whose indices or values lie outside their views;
#  - a node graph whose nodes share children (2^40 paths through 41 nodes:
#    it took all memory, or hours) and one with a cycle;
#  - a float index accessor, a colour factor of 1e30, a node scale of
#    1e300 (vertices at infinity), a number 1e999.
set -u
Q=$TESTS/fixtures/gltf/quad.gltf
K=$TESTS/render/face.keys
status=0
edit() {  # name perl-code: the quad with $d (the decoded JSON) changed
	perl -MJSON::PP -e 'local $/; open my $f, "<", $ARGV[0] or die; my $d = decode_json(<$f>); '"$2"'; print JSON::PP->new->canonical->encode($d)' "$Q" >"$TMP/$1.gltf" ||
		{ echo "FAIL: cannot make $1.gltf"; status=1; }
}
expect() {  # name substring-of-the-message
	local st lines
	timeout 60 "$BIN/iface-render" -q --size 32x24 -c "$TMP/$1.gltf" -o "$TMP/$1.png" --end 0 <"$K" >/dev/null 2>"$TMP/$1.err"
	st=$?
	lines=$(wc -l <"$TMP/$1.err")
	if [ $st != 2 ] || [ "$lines" != 1 ] || ! grep -q -- "$2" "$TMP/$1.err"; then
		echo "FAIL $1: exit $st, $lines lines: $(head -c 600 "$TMP/$1.err")"; status=1
	fi
	[ -e "$TMP/$1.png" ] && { echo "FAIL $1: wrote a picture"; status=1; }
}

edit negative-offset '$d->{bufferViews}[1]{byteOffset} = -48'
expect negative-offset 'bufferViews\[1\].byteOffset: -48 is not a whole number in \[0, 300\]'
edit huge-offset '$d->{bufferViews}[1]{byteOffset} = 9223372036854775807'
expect huge-offset 'bufferViews\[1\].byteOffset: 9.2233720368547758e+18 is not a whole number'
edit fraction-length '$d->{bufferViews}[0]{byteLength} = 47.5'
expect fraction-length 'bufferViews\[0\].byteLength: 47.5 is not a whole number'
edit huge-stride '$d->{bufferViews}[0]{byteStride} = 4611686018427387904'
expect huge-stride 'byteStride: 4.6116860184273879e+18 is not a whole number in \[0, 252\]'
edit huge-count '$d->{accessors}[0]{count} = 1e15; delete $d->{accessors}[0]{bufferView}'
expect huge-count 'accessors\[0\].count: 1000000000000000 is not a whole number in \[0, 16777216\]'
edit accessor-offset '$d->{accessors}[0]{byteOffset} = 40'
expect accessor-offset 'accessors\[0\] lies outside its buffer view'
edit sparse-indices '$d->{accessors}[1]{sparse} = { count => 4, indices => { bufferView => 6, byteOffset => 8, componentType => 5125 }, values => { bufferView => 0 } }'
expect sparse-indices 'accessors\[1\].sparse lies outside its buffer views'
edit sparse-values '$d->{accessors}[1]{sparse} = { count => 3, indices => { bufferView => 6, componentType => 5123 }, values => { bufferView => 0, byteOffset => 24 } }'
expect sparse-values 'accessors\[1\].sparse lies outside its buffer views'
edit shared-children '$d->{nodes} = [ (map { { children => [ $_ + 1, $_ + 1 ] } } 0 .. 39), { mesh => 0 } ]'
expect shared-children 'nodes\[40\] is reached twice'
edit cycle '$d->{nodes} = [ { children => [1] }, { mesh => 0, children => [0] } ]'
expect cycle 'nodes\[0\] is reached twice'
edit float-indices '$d->{accessors}[6]{componentType} = 5126; $d->{accessors}[6]{count} = 3'
expect float-indices 'accessors\[6\]: unsupported type SCALAR or component type 5126'
edit colour '$d->{materials}[0]{pbrMetallicRoughness}{baseColorFactor}[0] = 1e30'
expect colour 'materials\[0\]: a baseColorFactor outside \[0, 1\]'
edit far-scale '$d->{nodes}[0]{scale} = [1e300, 1, 1]'
expect far-scale 'meshes\[0\]: a vertex beyond 1e+09'
edit missing-mesh '$d->{nodes}[0]{mesh} = 1e30'
expect missing-mesh 'nodes\[0\] names meshes\[1e+30\], which does not exist'
sed 's/"byteLength": 300/"byteLength": 1e999/' "$Q" >"$TMP/overflow.gltf"
expect overflow 'a number too large for a double'
exit $status
