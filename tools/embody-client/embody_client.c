/* embody-client: see client.h. Exit status 0 when every frame ran. */
#include "client.h"

#include <stdio.h>

int main(int argc, char **argv)
{
	ebc_client client = {0};
	if (!ebc_options_parse(argc, argv, &client.options))
		return 2;
	bool ok = ebc_client_create(&client) && ebc_run(&client);
	ebc_client_destroy(&client);
	return ok ? 0 : 1;
}
