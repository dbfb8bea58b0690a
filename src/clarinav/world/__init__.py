"""World maps: convex regions, doors, start and forbidden regions, loaded from validated YAML."""

from clarinav.world.generate import grid_world
from clarinav.world.loader import load_world, world_from_dict, world_from_yaml
from clarinav.world.model import Door, MapGrid, Place, Region, World

__all__ = ["Door", "MapGrid", "Place", "Region", "World", "grid_world", "load_world", "world_from_dict", "world_from_yaml"]
