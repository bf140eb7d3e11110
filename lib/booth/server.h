/* server.h - iface-boothd's HTTP server on libmicrohttpd (one thread per
 * connection): the pages of its folder, and the API the pages use.
 *
 *   GET  /, /tune, /NAME.EXT     the visitor's page (index.html), the
 *                                animator's (tune.html), their assets
 *   GET  /api/config             lines, characters, expressions, limits,
 *                                the stylize parameters
 *   POST /api/prepare?line=N&character=C&expression=E
 *                                start the workers for the take about to
 *                                be recorded (the visitor pressed record)
 *   POST /api/take?line=N&character=C&expression=E   body: the take (WAV)
 *                                the video (fragmented MP4) as it is drawn
 *   GET  /api/takes              the takes the tuning page may pick
 *   POST /api/tune/upload?character=C&text=T   body: WAV; aligned, its id
 *   GET  /api/tune/plot?take=ID&character=C&cut=..  raw and stylized keys (PNG)
 *   POST /api/tune/render?take=ID&character=C&cut=..  the take re-rendered
 *   POST /api/tune/save?character=C&cut=..  into the character's
 *                                character.conf (atomically, after a backup)
 *
 * Every failure is a 4xx/5xx with {"error": CODE, "message": "..."}
 * (booth.h's codes).  One video is rendered at a time: a second waits a
 * moment, then gets 503 "busy".
 */
#ifndef IFACE_BOOTH_SERVER_H
#define IFACE_BOOTH_SERVER_H

#include "booth/booth.h"

/* "HOST:PORT", "[IPV6]:PORT" into c (port 0: any free one); dies naming
 * the option on anything else. */
void booth_parse_listen(struct booth_config *c, const char *option, const char *spec);
/* Load, listen, print the URL on standard output, serve until SIGINT,
 * SIGTERM or SIGHUP; then remove the temporary takes.  Dies when it cannot
 * start. */
void booth_serve(struct booth_config *c);

#endif
