"""Command-line interface: `clarinav COMMAND --help` documents each command."""
