/* utf8.h - decoding and encoding single UTF-8 code points, for the modules
 * that read text character by character (g2p, kana, cmudict).  textin.h
 * checks whole lines; this walks them.
 */
#ifndef IFACE_UTF8_H
#define IFACE_UTF8_H

#include <stddef.h>
#include <stdint.h>

/* Decode the code point at s (len bytes available) into *cp and return its
 * length in bytes (1-4); returns 0 for an invalid or truncated sequence
 * (then *cp is the byte itself). */
size_t utf8_decode(const char *s, size_t len, uint32_t *cp);
/* Append cp to buf (which has room for 4 more bytes); returns the length. */
size_t utf8_encode(uint32_t cp, char *buf);

#endif
