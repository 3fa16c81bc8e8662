# the stride CLI (filled in by the CLI issue)
