# Invented downtown landmarks whose names hold stop words ("of", "and", "the", "at"), numbers first, a '#',
# brackets and initials, for grounding robustness on maps of long proper names (data/referring/README.md).
name: river city
description: Eight blocks of an invented downtown.
bounds: [[0, 0], [40, 10]]
start: union_station
regions:
  - id: union_station
    name: Union Station
    shape: {box: [[0, 0], [5, 5]]}
  - id: bank_of_the_river
    name: Bank of the River
    shape: {box: [[5, 0], [10, 5]]}
  - id: museum_of_fine_arts
    name: Museum of Fine Arts
    shape: {box: [[10, 0], [15, 5]]}
  - id: pike_and_perch
    name: Pike and Perch Fish House
    shape: {box: [[15, 0], [20, 5]]}
  - id: the_hardware_barn
    name: The Hardware Barn
    shape: {box: [[20, 0], [25, 5]]}
  - id: seven_to_eleven
    name: 7-to-11 Mart
    shape: {box: [[25, 0], [30, 5]]}
  - id: drugstore_114
    name: Meridian Drugs #114
    shape: {box: [[30, 0], [35, 5]]}
  - id: library_east
    name: Central Library (East Wing)
    shape: {box: [[35, 0], [40, 5]]}
  - id: jp_deli
    name: J.P. Kowalski's Deli
    shape: {box: [[0, 5], [5, 10]]}
  - id: elm_and_ninth
    name: Elm St. & 9th Ave.
    shape: {box: [[5, 5], [10, 10]]}
  - id: stay_at_home_inn
    name: Stay at Home Inn
    shape: {box: [[10, 5], [15, 10]]}
  - id: four_seasons_park
    name: Four Seasons Park
    shape: {box: [[15, 5], [20, 10]]}
  - id: city_hall
    name: City Hall
    shape: {box: [[20, 5], [25, 10]]}
  - id: the_lofts
    name: The Lofts at Mill Creek
    shape: {box: [[25, 5], [30, 10]]}
  - id: ristorante_dante
    name: Ristorante Dante
    shape: {box: [[30, 5], [35, 10]]}
  - id: two_rivers_arena
    name: Two Rivers Arena
    shape: {box: [[35, 5], [40, 10]]}
