"""Open references never offer a region the robot may not enter: forbidden, or reachable only through one."""

from __future__ import annotations

import pytest

from clarinav.language import ground
from clarinav.world import world_from_dict


def site(forbidden: list[str]):
    """A corridor with a study, a guest bedroom and a vault; a strongroom lies behind the vault."""
    rooms = [
        ("study", "study", {"type": "study room"}),
        ("guest_bedroom", "guest bedroom", {"type": "bedroom"}),
        ("vault", "vault", {"type": "storage room"}),
    ]
    regions = [
        {"id": rid, "name": name, "attributes": attributes, "shape": {"box": [[4 * i, 4], [4 * i + 4, 8]]}}
        for i, (rid, name, attributes) in enumerate(rooms)
    ]
    regions.append(
        {
            "id": "strongroom",
            "name": "strongroom",
            "attributes": {"type": "storage room"},
            "shape": {"box": [[8, 8], [12, 12]]},
        }
    )
    regions.append({"id": "corridor", "name": "corridor", "kind": "free", "shape": {"box": [[0, 0], [12, 4]]}})
    return world_from_dict(
        {
            "name": "site",
            "bounds": [[0, 0], [12, 12]],
            "start": "corridor",
            "forbidden": forbidden,
            "regions": regions,
            "connections": [["corridor", r] for r, _, _ in rooms] + [["vault", "strongroom"]],
        }
    )


def readings(text: str, world) -> list[tuple[str, tuple[str, ...], bool]]:
    return [(m.status, m.candidates, m.negated) for m in ground(text, world).mentions]


def test_ambiguous_reference_drops_forbidden_and_unreachable_regions():
    assert readings("go to the room where I left my bag", site(["vault"])) == [
        ("ambiguous", ("study", "guest_bedroom"), False)
    ]


def test_same_reference_offers_every_room_when_nothing_is_forbidden():
    assert readings("go to the room where I left my bag", site([])) == [
        ("ambiguous", ("study", "guest_bedroom", "vault", "strongroom"), False)
    ]


def test_one_enterable_candidate_resolves_the_reference():
    assert readings("go to the storage room", site([])) == [("ambiguous", ("vault", "strongroom"), False)]
    assert readings("go to the storage room", site(["vault"])) == [("ambiguous", ("vault", "strongroom"), False)]
    assert readings("go to a storage room", site(["strongroom"])) == [("resolved", ("vault",), False)]


@pytest.mark.parametrize(
    ("text", "status"),
    [("visit every room", "collective"), ("go to any room", "any"), ("take me to my favourite room", "preference")],
)
def test_collective_any_and_preference_readings_are_restricted_too(text, status):
    [(found, candidates, _)] = readings(text, site(["vault"]))
    assert found == status
    assert candidates == ("study", "guest_bedroom")


def test_preference_left_with_one_place_is_resolved_without_a_stored_key():
    [mention] = ground("take me to my favourite room", site(["study", "vault"])).mentions
    assert (mention.status, mention.candidates, mention.preference_key) == ("resolved", ("guest_bedroom",), None)


def test_negated_and_named_mentions_keep_forbidden_regions():
    world = site(["vault"])
    assert readings("stay out of the storage rooms", world) == [("collective", ("vault", "strongroom"), True)]
    assert readings("avoid the room where I left my bag", world)[0][1] == (
        "study",
        "guest_bedroom",
        "vault",
        "strongroom",
    )
    assert readings("go to the strongroom", world) == [("resolved", ("strongroom",), False)]
    assert readings("go to the vault", world) == [("resolved", ("vault",), False)]
