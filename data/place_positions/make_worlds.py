"""Writes the two maps of the place-position set: long proper names with digits, '&', '/', ',', '#' and
parentheses, 12 places in 6 m boxes above and below one free strip that touches them all."""

from __future__ import annotations

import re
from pathlib import Path

import yaml

HERE = Path(__file__).resolve().parent
WORLDS = {
    "westbrook_medical": ("A hospital campus with long proper names.", "walkway", [
        "Alvarez Pavilion (Cardiology)", "Parking Garage P2 - Visitors", "Building 9, Suite 300",
        "Chen Family Cancer Institute", "Ronald & Mary Fisk Atrium", "Emergency Department - Ambulance Bay",
        "Gift Shop / Florist", "Lab A14", "Kirkland Rehabilitation Center", "Main Cafeteria (Level 1)",
        "Blood Donation Center #2", "Okafor Children's Wing"]),
    "harbor_central": ("A rail and ferry station with long proper names.", "hall", [
        "Track 9 - Northbound", "Ferry Pier 3 (Ocean Line)", "Ticket Office / Customer Service",
        "Bike Share Dock, West Entrance", "Greenleaf Deli & Bakery", "Bus Bay D7", "Waiting Room (North)",
        "Left Luggage Lockers", "Transit Police Post #1", "Platform 2 - Coastal Express", "Marlow Bookshop",
        "Quayside Taxi Stand"]),
}


def region_id(name: str) -> str:
    return re.sub(r"[^a-z0-9]+", "_", name.lower()).strip("_")


def world(name: str, description: str, free: str, places: list[str]) -> dict:
    half = len(places) // 2
    regions = [{"id": free, "name": free, "kind": "free", "shape": {"box": [[0, 6], [6 * half, 10]]}}]
    for k, place in enumerate(places):
        x, top = 6 * (k % half), k >= half
        box = [[x, 10], [x + 6, 16]] if top else [[x, 0], [x + 6, 6]]
        regions.append({"id": region_id(place), "name": place, "shape": {"box": box}})
    return {"name": name, "description": description, "bounds": [[0, 0], [6 * half, 16]], "start": free,
            "regions": regions, "connections": [[free, region_id(p)] for p in places]}


if __name__ == "__main__":
    for name, (description, free, places) in WORLDS.items():
        text = yaml.safe_dump(world(name, description, free, places), sort_keys=False, allow_unicode=True)
        (HERE / f"{name}.yaml").write_text(f"# {description} Written by make_worlds.py.\n" + text)
