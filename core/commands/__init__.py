"""One module per ``glyphsmith`` subcommand (see core.cli)."""
