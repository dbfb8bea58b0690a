# A university campus whose buildings and offices have long institutional names.
# Written by data/referring/make_brand_worlds.py.
name: bayside university
description: A university campus whose buildings and offices have long institutional
  names.
bounds:
- - 0
  - 0
- - 36
  - 30
start: rsf
regions:
- id: rsf
  name: Recreational Sports Facility
  shape:
    box:
    - - 0
      - 0
    - - 6
      - 6
- id: admissions
  name: Office of Undergraduate Admissions
  shape:
    box:
    - - 6
      - 0
    - - 12
      - 6
- id: chemistry
  name: Department of Chemistry - Hildebrand Hall
  shape:
    box:
    - - 12
      - 0
    - - 18
      - 6
- id: union
  name: Martin Luther King Jr. Student Union
  shape:
    box:
    - - 18
      - 0
    - - 24
      - 6
- id: sproul
  name: Sproul Hall (Administration)
  shape:
    box:
    - - 24
      - 0
    - - 30
      - 6
- id: doe
  name: Doe Memorial Library
  shape:
    box:
    - - 30
      - 0
    - - 36
      - 6
- id: bechtel
  name: Bechtel Engineering Center
  shape:
    box:
    - - 0
      - 6
    - - 6
      - 12
- id: psychology
  name: Department of Psychology - Tolman Hall
  shape:
    box:
    - - 6
      - 6
    - - 12
      - 12
- id: haas
  name: Haas School of Business
  shape:
    box:
    - - 12
      - 6
    - - 18
      - 12
- id: tang
  name: University Health Services - Tang Center
  shape:
    box:
    - - 18
      - 6
    - - 24
      - 12
- id: crossroads
  name: Crossroads Residential Dining
  shape:
    box:
    - - 24
      - 6
    - - 30
      - 12
- id: ucpd
  name: University Police Department
  shape:
    box:
    - - 30
      - 6
    - - 36
      - 12
- id: career
  name: Career Center
  shape:
    box:
    - - 0
      - 12
    - - 6
      - 18
- id: finaid
  name: Financial Aid & Scholarships Office
  shape:
    box:
    - - 6
      - 12
    - - 12
      - 18
- id: registrar
  name: Office of the Registrar
  shape:
    box:
    - - 12
      - 12
    - - 18
      - 18
- id: soda
  name: Soda Hall - Electrical Engineering & Computer Sciences
  shape:
    box:
    - - 18
      - 12
    - - 24
      - 18
- id: evans
  name: Evans Hall - Department of Mathematics
  shape:
    box:
    - - 24
      - 12
    - - 30
      - 18
- id: greek
  name: Hearst Greek Theatre
  shape:
    box:
    - - 30
      - 12
    - - 36
      - 18
- id: stadium
  name: California Memorial Stadium
  shape:
    box:
    - - 0
      - 18
    - - 6
      - 24
- id: student_store
  name: Cal Student Store
  shape:
    box:
    - - 6
      - 18
    - - 12
      - 24
- id: ihouse
  name: International House
  shape:
    box:
    - - 12
      - 18
    - - 18
      - 24
- id: music
  name: Department of Music - Morrison Hall
  shape:
    box:
    - - 18
      - 18
    - - 24
      - 24
- id: biology
  name: Valley Life Sciences Building
  shape:
    box:
    - - 24
      - 18
    - - 30
      - 24
- id: economics
  name: Department of Economics - Evans Annex
  shape:
    box:
    - - 30
      - 18
    - - 36
      - 24
- id: parking
  name: Parking & Transportation Office
  shape:
    box:
    - - 0
      - 24
    - - 6
      - 30
