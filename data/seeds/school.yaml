# The school: three classrooms (1 yellow, 2 green, 3 blue and big), chemistry and biology labs, two
# restrooms, a forbidden boiler room; the robot starts at the main entrance.
world: school
ambiguous:
  - {text: "Go to [the classroom] and then to the gym.", spans: [the classroom], ltl: "F({0} & F(gym))"}
  - {text: "Take the microscope to [the lab].", spans: [the lab], ltl: "F({0})"}
  - {text: "Go to [the restroom] after the cafeteria.", spans: [the bathroom], ltl: "F(cafeteria & F({0}))"}
  - {text: "Go to [the room where the exam is].", spans: [[classroom_1, classroom_2, classroom_3, gym, library]], ltl: "F({0})", replies: ["the exam is in {the}", "{the}", "{name}"]}
  - {text: "Go to [the room where Mrs. Lee teaches].", spans: [the classroom], ltl: "F({0})", replies: ["she teaches in {name}", "{name}", "{the}"]}
  - {text: "Bring the chalk to [the small classroom].", spans: [[classroom_1, classroom_2]], ltl: "F({0})"}
  - {text: "Go to [the science room].", spans: [[chemistry_lab, biology_lab]], ltl: "F({0})"}
  - {text: "Go to [the room where the students are waiting].", spans: [[classroom_1, classroom_2, classroom_3, gym, cafeteria, library]], ltl: "F({0})"}
  - {text: "Go to [the purple classroom].", spans: [the classroom], ltl: "F({0})", question: "There is no purple classroom. Which classroom do you mean: {options}?"}
  - {text: "Go to [the lab] but never enter the boiler room.", spans: [the lab], ltl: "F({0}) & G(!boiler_room)"}
  - {text: "Go to [the classroom] and then [the lab].", spans: [the classroom, the lab], ltl: "F({0} & F({1}))"}
  - {text: "Check [the room where the fire alarm went off].", spans: [rooms], ltl: "F({0})"}
  - {text: "Go to [the room next to the library].", spans: [[classroom_3, principal_office]], ltl: "F({0})"}
  - {text: "Go to [the classroom on the corner].", spans: [[classroom_1, classroom_3]], ltl: "F({0})"}
  - {text: "Go to [the room with the projector].", spans: [[classroom_1, classroom_2, classroom_3, library]], ltl: "F({0})"}
  - {text: "Go to the library and then [the classroom].", spans: [the classroom], ltl: "F(library & F({0}))"}
  - {text: "Go to [the restroom] and then back to the entrance.", spans: [the bathroom], ltl: "F({0} & F(main_entrance))"}
  - {text: "Take the lost backpack to [the room where it was found].", spans: [rooms], ltl: "F({0})"}
  - {text: "Don't enter [the lab] before you get to the gym.", spans: [the lab], ltl: "!{0} U gym"}
  - {text: "Pick up the worksheets in [the classroom] and bring them to the staff room.", spans: [the classroom], ltl: "F({0} & F(staff_room))"}
  - {text: "Go to [the room where the science fair is].", spans: [[gym, cafeteria, library, chemistry_lab, biology_lab]], ltl: "F({0})"}
clear:
  - ["Go to classroom 2.", "F(classroom_2)"]
  - ["Go to the chemistry lab and then the biology lab.", "F(chemistry_lab & F(biology_lab))"]
  - ["Go to the gym but never enter the boiler room.", "F(gym) & G(!boiler_room)"]
  - ["Visit all three classrooms in any order.", "F(classroom_1) & F(classroom_2) & F(classroom_3)"]
  - ["Go to the big classroom.", "F(classroom_3)"]
  - ["Go to the principal's office, then the staff room.", "F(principal_office & F(staff_room))"]
  - ["Go to either lab.", "F(chemistry_lab | biology_lab)"]
  - ["Go to the canteen and then the east restroom.", "F(cafeteria & F(east_restroom))"]
  - ["Don't enter the gym until you've been to the library.", "!gym U library"]
  - ["Go to the green classroom.", "F(classroom_2)"]
  - ["Go to the bio lab and wait there.", "F(G(biology_lab))"]
  - ["First the library, then classroom 1, and finally the main entrance.", "F(library & F(classroom_1 & F(main_entrance)))"]
  - ["Visit both restrooms.", "F(west_restroom) & F(east_restroom)"]
  - ["Go to the restroom by the entrance.", "F(west_restroom)"]
  - ["Go to the teachers' lounge avoiding the cafeteria.", "F(staff_room) & G(!cafeteria)"]
  - ["Go to the sports hall.", "F(gym)"]
  - ["Go to the third classroom, then the first one.", "F(classroom_3 & F(classroom_1))"]
  - ["Go to the yellow classroom and then the blue classroom.", "F(classroom_1 & F(classroom_3))"]
  - ["Stay out of the labs and go to the gym.", "F(gym) & G(!chemistry_lab & !biology_lab)"]
  - ["Visit the head's office.", "F(principal_office)"]
  - ["Go to any classroom.", "F(classroom_1 | classroom_2 | classroom_3)"]
  - ["Go to the chem lab, and after that the library.", "F(chemistry_lab & F(library))"]
  - ["Go to the dining hall and then come back to the front door.", "F(cafeteria & F(main_entrance))"]
  - ["Go down the hallway to the staff room.", "F(corridor & F(staff_room))"]
  - ["Go to the east toilets, never through the gym.", "F(east_restroom) & G(!gym)"]
  - ["Go to the biology lab without going into the chemistry lab.", "F(biology_lab) & G(!chemistry_lab)"]
preference:
  - {text: "Go to [my classroom] and then the staff room.", spans: [the classroom], key: my classroom, ltl: "F({0} & F(staff_room))"}
  - {text: "Go to [where I usually have lunch].", spans: [[cafeteria, staff_room, library, classroom_1, classroom_2, classroom_3]], key: lunch spot, ltl: "F({0})"}
