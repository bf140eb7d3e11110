/* path.h - file names: joining a folder and a name, and a file's folder.
 * Every module that builds a path from parts uses these. */
#ifndef IFACE_PATH_H
#define IFACE_PATH_H

/* dir + "/" + file, newly allocated; an absolute file is returned as it is. */
char *path_join(const char *dir, const char *file);
/* The folder of path ("." when it has no slash), newly allocated. */
char *path_dirname(const char *path);

#endif
