/* config.h - the compile-time options an installed volshade was built with.
 *
 * In the source tree this file records none: options.h's defaults and any -D
 * (VSH_DEFS) apply.  `make install` installs a generated config.h in its place
 * (tools/gen-config.sh) that defines each VSH_OPT_* with the value the archive
 * was built with, and stops a build that asks for another value of an option
 * marked "ABI: yes" in options.h.
 */
#ifndef VSH_CONFIG_H
#define VSH_CONFIG_H
#endif /* VSH_CONFIG_H */
