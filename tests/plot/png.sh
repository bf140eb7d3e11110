# iface-plot writes a real PNG of the requested size.
set -e
"$BIN/iface-plot" --size 800x300 -o "$TMP/p.png" "$TESTS/stylize/keys-native.in"
[ "$(head -c 8 "$TMP/p.png" | od -An -tx1 | tr -d ' \n')" = 89504e470d0a1a0a ]
# width and height live in the IHDR chunk, bytes 16..23, big-endian
[ "$(od -An -tx1 -j16 -N8 "$TMP/p.png" | tr -d " \n")" = 000003200000012c ]
