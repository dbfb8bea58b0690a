"""PreferenceStore behaviour, run on every backend: persistence, scoping, normalised keys, forget, checks."""

from __future__ import annotations

import threading
from datetime import timedelta

import pytest

from clarinav.errors import InputError
from clarinav.memory import Preference, StoreError, normalise_key, open_store


def test_preference_survives_reopening(location):
    with open_store(location) as store:
        written = store.set("alice", "favourite room", ["red_room"], "paper", "I love the red room")
    with open_store(location) as store:
        found = store.get("alice", "favourite room", "paper")
    assert found == written
    assert found.regions == ("red_room",) and found.utterance == "I love the red room"


def test_users_never_see_each_others_preferences(location):
    with open_store(location) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
        assert store.get("bob", "favourite room", "paper") is None
        assert store.list("bob") == []
        assert store.forget("bob") == 0
        store.set("bob", "favourite room", ["blue_room"], "paper")
        assert store.get("alice", "favourite room", "paper").regions == ("red_room",)
        assert store.get("bob", "favourite room", "paper").regions == ("blue_room",)
        assert {p.user for p in store.list("alice")} == {"alice"}


def test_lookup_in_another_world_finds_nothing(location):
    with open_store(location) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
        assert store.get("alice", "favourite room", "office") is None
        assert store.list("alice", world="office") == []


@pytest.mark.parametrize("spoken", ["Favorite room", "favourite  room", "my favourite room", "The FAVORITE room"])
def test_keys_are_normalised_on_write_and_read(location, spoken):
    with open_store(location) as store:
        store.set("alice", spoken, ["red_room"], "paper")
        assert store.get("alice", "favourite room", "paper").key == "favourite room"
        assert store.get("alice", "my favorite Room", "paper") is not None
        assert [p.key for p in store.list("alice")] == ["favourite room"]


def test_setting_again_replaces_the_preference(location):
    with open_store(location) as store:
        first = store.set("alice", "favourite room", ["red_room"], "paper", "red")
        second = store.set("alice", "favorite room", ["green_room", "blue_room"], "paper", "green or blue")
        assert store.list("alice") == [second]
    assert second.regions == ("green_room", "blue_room") and second.updated_at >= first.updated_at


def test_regions_keep_order_and_drop_duplicates(location):
    with open_store(location) as store:
        stored = store.set("alice", "quiet rooms", ["blue_room", "red_room", "blue_room"], "paper")
        assert stored.regions == ("blue_room", "red_room")
        assert store.get("alice", "quiet rooms", "paper").regions == ("blue_room", "red_room")


def test_forget_by_key_by_world_and_everything(location):
    with open_store(location) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
        store.set("alice", "quiet room", ["blue_room"], "paper")
        store.set("alice", "favourite room", ["kitchen"], "house")
        store.set("alice", "quiet room", ["bedroom_1"], "house")
        store.set("bob", "favourite room", ["red_room"], "paper")
        assert store.forget("alice", key="Favorite Room", world="paper") == 1
        assert store.get("alice", "favourite room", "paper") is None
        assert store.forget("alice", key="nothing like this") == 0
        assert store.forget("alice", key="favourite room") == 1
        assert store.forget("alice", world="house") == 1
        assert [(p.world, p.key) for p in store.list("alice")] == [("paper", "quiet room")]
        assert store.forget("alice") == 1
        assert store.list("alice") == []
        assert store.get("bob", "favourite room", "paper") is not None


def test_list_is_ordered_by_world_then_key_and_filters_by_world(location):
    with open_store(location) as store:
        for world, key in [("paper", "quiet room"), ("house", "favourite room"), ("paper", "favourite room")]:
            store.set("alice", key, ["hall"], world)
        assert [(p.world, p.key) for p in store.list("alice")] == [
            ("house", "favourite room"), ("paper", "favourite room"), ("paper", "quiet room")]
        assert [p.key for p in store.list("alice", world="paper")] == ["favourite room", "quiet room"]


def test_values_round_trip_exactly(location):
    with open_store(location) as store:
        written = store.set("zoë@example.org", "lieblingsraum", ["red_room"], "paper",
                            "Das rote Zimmer, bitte!\n'quotes' and \"double\"; DROP TABLE preferences")
        found = store.get("zoë@example.org", "Lieblingsraum", "paper")
    assert isinstance(found, Preference) and found == written
    assert found.updated_at.utcoffset() == timedelta(0)


@pytest.mark.parametrize("call", [
    pytest.param(lambda s: s.set("", "favourite room", ["red_room"], "paper"), id="empty user"),
    pytest.param(lambda s: s.set(" alice", "favourite room", ["red_room"], "paper"), id="padded user"),
    pytest.param(lambda s: s.set("alice\n", "favourite room", ["red_room"], "paper"), id="control in user"),
    pytest.param(lambda s: s.set("alice", "the", ["red_room"], "paper"), id="empty key"),
    pytest.param(lambda s: s.set("alice", "favourite room", "red_room", "paper"), id="regions as string"),
    pytest.param(lambda s: s.set("alice", "favourite room", [], "paper"), id="no regions"),
    pytest.param(lambda s: s.set("alice", "favourite room", ["Red Room"], "paper"), id="bad region id"),
    pytest.param(lambda s: s.set("alice", "favourite room", ["red_room"], ""), id="empty world"),
    pytest.param(lambda s: s.set("alice", "favourite room", ["red_room"], "paper", None), id="no utterance"),
    pytest.param(lambda s: s.get(None, "favourite room", "paper"), id="get without user"),
    pytest.param(lambda s: s.forget("alice", key=""), id="forget empty key"),
    pytest.param(lambda s: s.list("alice", world=" paper "), id="padded world"),
])
def test_bad_arguments_raise_input_error_and_write_nothing(location, call):
    with open_store(location) as store:
        with pytest.raises(InputError):
            call(store)
        assert store.list("alice") == []


def test_closed_store_refuses_calls(location):
    store = open_store(location)
    with store:
        store.set("alice", "favourite room", ["red_room"], "paper")
    store.close()
    with pytest.raises(StoreError, match="closed"):
        store.get("alice", "favourite room", "paper")


def test_one_store_can_be_shared_by_threads(location):
    with open_store(location) as store:
        def write(thread: int) -> None:
            for index in range(50):
                store.set("alice", f"t{thread} {index}", ["hall"], "paper")

        threads = [threading.Thread(target=write, args=(n,)) for n in range(4)]
        for thread in threads:
            thread.start()
        for thread in threads:
            thread.join()
        assert len(store.list("alice")) == 200


def test_region_id_rule_is_the_world_loaders():
    from clarinav.memory.store import REGION_ID as memory_rule
    from clarinav.world.model import REGION_ID as world_rule

    assert memory_rule.pattern == world_rule.pattern


def test_a_failed_write_changes_nothing_and_leaves_the_store_usable(location, raw_query):
    with open_store(location) as store:
        store.set("alice", "favourite room", ["red_room"], "paper")
        if location.startswith(("postgresql://", "postgres://")):
            raw_query(location, "CREATE FUNCTION refuse() RETURNS trigger LANGUAGE plpgsql AS $$ BEGIN "
                      "IF NEW.key = 'refused' THEN RAISE EXCEPTION 'refused by test'; END IF; RETURN NEW; END $$")
            raw_query(location, "CREATE TRIGGER refuse BEFORE INSERT ON preferences FOR EACH ROW "
                      "EXECUTE FUNCTION refuse()")
        else:
            raw_query(location, "CREATE TRIGGER refuse BEFORE INSERT ON preferences WHEN NEW.key = 'refused' "
                      "BEGIN SELECT RAISE(ABORT, 'refused by test'); END")
        with pytest.raises(StoreError, match="refused by test"):
            store.set("alice", "refused", ["hall"], "paper")
        store.set("alice", "quiet room", ["blue_room"], "paper")
        assert [p.key for p in store.list("alice")] == ["favourite room", "quiet room"]


# Keys as the earlier rule (its own American -> British table) stored them, with what a person typed then.
STORED_BEFORE = [("My favorite color", "favourite colour"), ("the favourite room", "favourite room"),
                 ("Gray room", "grey room"), ("the robot's charging center", "robot charging centre"),
                 ("metre room", "metre room"), ("meter hall", "meter hall"), ("my storey", "storey"),
                 ("the programme room", "programme room"), ("reading room", "reading room")]


@pytest.mark.parametrize(("typed", "stored"), STORED_BEFORE)
def test_keys_stored_by_the_earlier_spelling_rule_still_match(location, typed, stored):
    with open_store(location) as store:
        store._upsert("alice", "paper", stored, ("red_room",), typed)  # the row exactly as that version wrote it
        for spoken in (typed, stored):
            assert store.get("alice", spoken, "paper").regions == ("red_room",)
        [listed] = store.list("alice")
        assert listed.key == normalise_key(typed) and listed.utterance == typed
        store.set("alice", typed, ["blue_room"], "paper")
        assert [(p.key, p.regions) for p in store.list("alice")] == [(normalise_key(typed), ("blue_room",))]
        assert store.forget("alice", key=stored) == 1 and store.list("alice") == []


def test_a_key_stored_in_both_spellings_reads_as_the_newest(location):
    with open_store(location) as store:
        store._upsert("alice", "paper", "metre room", ("red_room",), "")
        store._upsert("alice", "paper", "meter room", ("blue_room",), "")
        assert store.get("alice", "the Metre room", "paper").regions == ("blue_room",)
        assert [(p.key, p.regions) for p in store.list("alice")] == [("meter room", ("blue_room",))]
        assert store.forget("alice", key="meter room", world="paper") == 2
