/* The client's optional parts (see ebc_extension in client.h). Add an entry
 * before the NULL and its implementation in a file of its own. */
#include "client.h"

const ebc_extension *const ebc_extensions[] = {
	NULL,
};
const int ebc_extension_count =
	(int)(sizeof(ebc_extensions) / sizeof(ebc_extensions[0])) - 1;
