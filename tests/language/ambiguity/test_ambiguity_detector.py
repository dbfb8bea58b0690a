"""The map-aware detector on a small hand-written set (TF-IDF, few trees: fast and deterministic)."""

from __future__ import annotations

import pytest

from clarinav.errors import InputError
from clarinav.language.ambiguity import AmbiguityDetector, clean_instruction
from clarinav.language.embedders.tfidf import TfidfEmbedder
from clarinav.world import load_world
from clarinav.world.loader import world_from_dict

OFFICE_AMBIGUOUS = ["Go to the meeting room.", "Visit the meeting room and then the kitchen.",
                    "Head to the office, then come back.", "Take me to the meeting room please.",
                    "Go to the meeting room after the lab.", "Swing by the office.",
                    "Drop by the meeting room and then Ana's office.", "Navigate to the office next to the lab."]
OFFICE_CLEAR = ["Go to the kitchen.", "Visit the lab and then the library.", "Head to Ana's office, then come back.",
                "Go to meeting room A.", "Take me to the small meeting room.", "Go to Ben's office and avoid the lab.",
                "Visit the library, then the kitchen.", "Go to the restroom."]
OFFICE_PREFERENCE = ["Go to the room I like the most.", "Take me to my favourite room.",
                     "Visit the room I prefer, then the kitchen.", "Go to my favourite place and come back.",
                     "Head to the room I like best.", "Go to the place I usually relax in."]
PAPER_AMBIGUOUS = ["Go to the room.", "Visit the room and then the red room.", "Go to the illuminated space.",
                   "Head to the crimson chamber.", "Go to the room, then the blue room.", "Pass by the room."]
PAPER_CLEAR = ["Go to the red room.", "Visit the green room and then the blue room.", "Go to the hall.",
               "Head to the blue room, avoiding the red room.", "Go to the green room.", "Return to the start area."]


@pytest.fixture(scope="module")
def worlds():
    from clarinav.language.ambiguity.data import worlds_dir

    return {name: load_world(worlds_dir() / f"{name}.yaml") for name in ("office", "paper")}


@pytest.fixture(scope="module")
def detector(worlds):
    rows = ([(t, "office", "ambiguous") for t in OFFICE_AMBIGUOUS] + [(t, "office", "clear") for t in OFFICE_CLEAR]
            + [(t, "office", "preference") for t in OFFICE_PREFERENCE]
            + [(t, "paper", "ambiguous") for t in PAPER_AMBIGUOUS] + [(t, "paper", "clear") for t in PAPER_CLEAR])
    model = AmbiguityDetector(TfidfEmbedder(), n_estimators=15, inner_folds=2, random_state=0)
    return model.fit([r[0] for r in rows], [worlds[r[1]] for r in rows], [r[2] for r in rows],
                     [f"g{i}" for i in range(len(rows))], extra_clear=["go to the blue room", "visit the green room"])


def test_ambiguous_phrase_is_reported_with_its_candidate_regions(detector, worlds):
    analysis = detector.analyze("Please go to the meeting room and then the library", worlds["office"])
    assert analysis.ambiguous
    assert 0.5 <= analysis.ambiguity <= 1.0
    span = analysis.spans[0]
    assert analysis.text[span.start:span.end] == span.text
    assert set(span.candidates) == {"meeting_room_a", "meeting_room_b"}


def test_same_words_are_clear_on_a_map_with_one_meeting_room(detector):
    one_room = world_from_dict({"name": "one", "bounds": [[0, 0], [20, 10]], "start": "hall", "regions": [
        {"id": "hall", "name": "hall", "kind": "free", "shape": {"box": [[0, 0], [10, 10]]}},
        {"id": "meeting_room", "name": "meeting room", "shape": {"box": [[10, 0], [20, 10]]}}],
        "connections": [["hall", "meeting_room"]]})
    analysis = detector.analyze("Please go to the meeting room", one_room)
    assert not analysis.ambiguous
    assert analysis.spans == ()
    assert analysis.ambiguity < 0.5


def test_clear_and_preference_instructions(detector, worlds):
    clear = detector.analyze("Go to the library and then the kitchen.", worlds["office"])
    assert not clear.ambiguous and not clear.needs_preference
    preference = detector.analyze("Go to the room I like the most", worlds["office"])
    assert preference.needs_preference and not preference.ambiguous
    assert preference.to_json()["needs_preference"] is True


def test_a_preference_phrase_does_not_settle_another_ambiguous_phrase(detector, worlds):
    both = detector.analyze("Go to the meeting room, then to the room I like the most", worlds["office"])
    assert both.ambiguous and both.needs_preference
    assert [span.text for span in both.spans] == ["the meeting room"]


def test_json_shape(detector, worlds):
    data = detector.analyze("Could you visit the meeting room?", worlds["office"]).to_json()
    assert set(data) >= {"text", "ambiguous", "ambiguity", "spans", "needs_preference"}
    assert isinstance(data["ambiguous"], bool) and 0.0 <= data["ambiguity"] <= 1.0
    assert set(data["spans"][0]) == {"text", "start", "end", "candidates"}


def test_saved_model_answers_the_same(detector, worlds, tmp_path):
    path = tmp_path / "model.pkl"
    detector.save(path)
    loaded = AmbiguityDetector.load(path)
    for text in ["Go to the meeting room.", "Go to the kitchen.", "Go to my favourite room"]:
        assert loaded.analyze(text, worlds["office"]) == detector.analyze(text, worlds["office"])


def test_fit_is_deterministic(detector, worlds):
    texts = OFFICE_AMBIGUOUS + OFFICE_CLEAR
    labels = ["ambiguous"] * len(OFFICE_AMBIGUOUS) + ["clear"] * len(OFFICE_CLEAR)
    fits = [AmbiguityDetector(TfidfEmbedder(), n_estimators=5, inner_folds=2, learn_preference=False).fit(
        texts, [worlds["office"]] * len(texts), labels, [str(i) for i in range(len(texts))]) for _ in range(2)]
    probe = "Visit the meeting room then the lab"
    assert fits[0].analyze(probe, worlds["office"]).ambiguity == fits[1].analyze(probe, worlds["office"]).ambiguity


@pytest.mark.parametrize("text, message", [("", "empty"), ("   \n", "empty"), ("go " * 40000, "limit"),
                                           ("Иди в красную комнату", "English"), ("12345 !!", "no words")])
def test_bad_instructions_are_input_errors(detector, worlds, text, message):
    with pytest.raises(InputError, match=message):
        detector.analyze(text, worlds["office"])


def test_control_characters_become_spaces_and_offsets_stay_valid(detector, worlds):
    assert clean_instruction("go\x00to\x07the kitchen") == "go to the kitchen"
    analysis = detector.analyze("Go to the\x1b meeting room", worlds["office"])
    assert all(analysis.text[s.start:s.end] == s.text for s in analysis.spans)


def test_non_english_latin_text_gets_a_warning(detector, worlds):
    assert detector.analyze("Geh bitte schnell zum Konferenzraum", worlds["office"]).warnings
    assert not detector.analyze("Go to the kitchen", worlds["office"]).warnings


def test_default_model_is_trained_once_then_loaded_from_the_cache(monkeypatch, tmp_path, worlds):
    from clarinav.language.ambiguity import data
    from clarinav.language.ambiguity.data import Example
    from clarinav.language.embedders.cache import CACHE_ENV

    monkeypatch.setenv(CACHE_ENV, str(tmp_path))
    examples = ([Example(t, "office", "ambiguous", f"a{i}") for i, t in enumerate(OFFICE_AMBIGUOUS)]
                + [Example(t, "office", "clear", f"c{i}") for i, t in enumerate(OFFICE_CLEAR)])
    calls = []
    monkeypatch.setattr(data, "load_examples", lambda: calls.append(1) or examples)
    monkeypatch.setattr(data, "public_clear_texts", lambda: ["go to the blue room"])
    monkeypatch.setattr(data, "_code_digest", lambda: "fixed")  # others may edit the code meanwhile
    first = AmbiguityDetector.load_default(embedder="tfidf", progress=False)
    second = AmbiguityDetector.load_default(embedder="tfidf", progress=False)
    assert len(calls) == 1
    assert len(list((tmp_path / "models").glob("ambiguity-tfidf-*.pkl"))) == 1
    probe = "Head over to the meeting room"
    assert first.analyze(probe, worlds["office"]) == second.analyze(probe, worlds["office"])
