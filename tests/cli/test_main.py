"""The `clarinav` entry point builds the parser of the named command alone, and every command otherwise."""

from __future__ import annotations

import subprocess
import sys

import pytest

from clarinav.cli.main import build_parser, command_names, main


def test_every_command_module_is_a_command_of_the_full_parser(capsys: pytest.CaptureFixture[str]) -> None:
    assert {"plan", "world", "chat", "serve"} <= set(command_names())
    with pytest.raises(SystemExit):
        build_parser().parse_args(["--help"])
    shown = capsys.readouterr().out
    assert all(name in shown for name in command_names())


def test_a_named_command_imports_only_its_own_module() -> None:
    probe = ("import sys, contextlib, io\nfrom clarinav.cli.main import main\n"
             "with contextlib.redirect_stdout(io.StringIO()):\n    main(['world', 'list'])\n"
             "print(sorted(m for m in sys.modules if m.startswith('clarinav.cli.') and m.count('.') == 2))\n")
    shown = subprocess.run([sys.executable, "-c", probe], capture_output=True, text=True, check=True).stdout
    assert shown.strip() == "['clarinav.cli.common', 'clarinav.cli.main', 'clarinav.cli.world']"


def test_an_unknown_command_lists_them_all(capsys: pytest.CaptureFixture[str]) -> None:
    with pytest.raises(SystemExit) as stop:
        main(["wrold", "show", "office"])
    assert stop.value.code == 2
    error = capsys.readouterr().err
    assert "invalid choice: 'wrold'" in error and all(name in error for name in command_names())
