/* datadir.h - where the installed data lives (viseme tables, shaders,
 * characters, acoustic models), found relative to the running program so
 * that both an installed tree (PREFIX/bin + PREFIX/share/iface) and the
 * source tree (bin/ beside characters/) work without configuration.
 * $IFACE_DATADIR overrides the search.
 */
#ifndef IFACE_DATADIR_H
#define IFACE_DATADIR_H

/* The full path of relpath (e.g. "characters/visemes.table") in the first
 * data directory that has it, or NULL.  The result is malloc'd. */
char *data_path(const char *relpath);
/* Like data_path, but dies naming what was looked for and where. */
char *data_path_or_die(const char *relpath);

#endif
