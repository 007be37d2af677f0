#include "loader_env.h"

#include <stdio.h>
#include <stdlib.h>
#include <sys/stat.h>

static void home_in(const char *dir, const char *name, const char *variable)
{
	char path[700];
	snprintf(path, sizeof(path), "%s/%s", dir, name);
	mkdir(path, 0700);
	setenv(variable, path, 1);
}

bool loader_env_setup(char *dir_template, const char *runtime_manifest)
{
	if (!mkdtemp(dir_template))
		return false;
	home_in(dir_template, "state", "XDG_STATE_HOME");
	home_in(dir_template, "config", "XDG_CONFIG_HOME");
	setenv("XR_RUNTIME_JSON", runtime_manifest, 1);
	setenv("EMBODY_REPLAY_FAST", "1", 1);
	unsetenv("EMBODY_REPLAY_LOOP");
	unsetenv("EMBODY_REPLAY_CONTROLLER");
	return true;
}

bool loader_env_remove(const char *dir)
{
	char command[800];
	snprintf(command, sizeof(command), "rm -rf '%s'", dir);
	return system(command) == 0;
}
