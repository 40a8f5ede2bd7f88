# Standard component plugins, one folder per role.
