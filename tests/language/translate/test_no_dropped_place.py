"""No translator ever drops a place the sentence names: a sentence naming a place the map lacks is refused
(exit 3 with the reason), whatever the place's role in the mission; a place said and taken back is left out;
any translator's answer that leaves out a place the grounding found is refused (`translate.checked`)."""

from __future__ import annotations

from pathlib import Path

import pytest

from clarinav.cli.main import main
from clarinav.language import ground
from clarinav.language.translate import Translation, TranslationError, checked, translate
from clarinav.language.translate.lifting import lift_instruction
from clarinav.ltl import parse
from clarinav.world import load_world

ROOT = Path(__file__).resolve().parents[3]
STATION_PATH = ROOT / "data" / "place_positions" / "harbor_central.yaml"
STATION = load_world(STATION_PATH)

UNKNOWN_IN_EVERY_ROLE = [
    ("Patrol Marlow Bookshop, the chemist and Pier 3 forever.", "the chemist"),
    ("keep visiting security and the bookshop", "security"),
    ("Visit Pier 3, then Gate B12, then Marlow Bookshop.", "Gate B12"),
    ("First, the cloakroom. After that, Pier 3. Finish at Marlow Bookshop.", "the cloakroom"),
    ("Go to Marlow Bookshop, but only after you've been to the arcade.", "the arcade"),
    ("Stay out of P9 until you reach Marlow Bookshop.", "P9"),
    ("Marlow Bookshop and the chemist should never be visited.", "the chemist"),
    ("Once you reach the newsagent, never go to Pier 3 again.", "the newsagent"),
    ("once u go to Pier 3 dont go to the newsagent after that", "the newsagent"),
    ("Visit Lost & Found at least three times.", "Lost & Found"),
    ("Whenever you visit the cloakroom, go to Marlow Bookshop afterwards.", "the cloakroom"),
    ("As soon as you reach Pier 3, go to platform #6 at the next step.", "platform #6"),
    ("Stay in the arcade until you reach Marlow Bookshop.", "the arcade"),
    ("Wait in Marlow Bookshop until the arcade.", "the arcade"),
    ("Go to Pier 3 first. After that, keep visiting Marlow Bookshop and security.", "security"),
]


@pytest.mark.parametrize("text, unknown", UNKNOWN_IN_EVERY_ROLE)
def test_a_place_the_map_lacks_is_refused_in_every_role(text: str, unknown: str) -> None:
    with pytest.raises(TranslationError, match=f"no region called '{unknown}'"):
        translate(text, STATION)
    assert unknown in [m.text for m in ground(text, STATION).unknown]  # so the dialog asks about it


def test_the_cli_refuses_with_exit_3_and_the_reason(capsys: pytest.CaptureFixture[str]) -> None:
    code = main(["translate", "--world", str(STATION_PATH), "patrol Marlow Bookshop and security forever"])
    assert code == 3
    assert "no region called 'security'" in capsys.readouterr().err


@pytest.mark.parametrize("text, kept, gone", [
    ("Go to the cloakroom — no wait, Pier 3 — and then Marlow Bookshop.", ["pier", "marlow"], "cloakroom"),
    ("patrol Marlow Bookshop and, um, Quayside Taxi Stand — wait, no, Pier 3", ["pier", "marlow"], "taxi"),
])
def test_a_place_taken_back_is_neither_kept_nor_asked_about(text: str, kept: list[str], gone: str) -> None:
    translation = translate(text, STATION)
    assert all(any(word in atom for atom in translation.formula.atoms()) for word in kept)
    assert not any(gone in atom for atom in translation.formula.atoms())
    assert gone not in lift_instruction(text, STATION).lifted


class _ForgetfulTranslator:
    """Stands for any other translator (an LLM): it answers the first place only."""

    name = "forgetful"

    def translate(self, text: str, world) -> Translation:
        formula = parse(f"F {ground(text, world).mentions[0].candidates[0]}")
        return Translation(ltl=str(formula), formula=formula, english="", translator=self.name)


def test_any_translator_that_drops_a_place_is_refused() -> None:
    with pytest.raises(TranslationError, match="leaves out places the instruction names: Pier 3"):
        translate("go to Marlow Bookshop and then Pier 3", STATION, translator=_ForgetfulTranslator())
    assert translate("go to Marlow Bookshop", STATION, translator=_ForgetfulTranslator()).ltl


def test_any_translator_is_refused_on_a_place_the_map_lacks() -> None:
    answer = _ForgetfulTranslator().translate("go to Marlow Bookshop and then the cloakroom", STATION)
    with pytest.raises(TranslationError, match="no region called 'the cloakroom'"):
        checked(answer, "go to Marlow Bookshop and then the cloakroom", STATION)
