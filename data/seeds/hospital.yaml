# The hospital floor: two wards with numbered rooms ("room 3" exists in both), two nurse stations, a
# forbidden operating theatre and MRI room; the robot starts at the main entrance.
world: hospital
ambiguous:
  - {text: "Go to [the room] and then pass by the pharmacy.", spans: [rooms -pharmacy], ltl: "F({0} & F(pharmacy))"}
  - {text: "Take the chart to [room 4], then to [the nurse station].", spans: [[ward_a_room_4, ward_b_room_4], the nurse station], ltl: "F({0} & F({1}))"}
  - {text: "Go to [room 3].", spans: [[ward_a_room_3, ward_b_room_3]], ltl: "F({0})", question: "Which room 3 do you mean: ward A room 3 or ward B room 3?", replies: ["the one in ward {ward}", "{name}", "ward {ward}"]}
  - {text: "Go to [the nurse station] and then to the pharmacy.", spans: [the nurse station], ltl: "F({0} & F(pharmacy))"}
  - {text: "Bring the medication to [the patient's room].", spans: [the patient room], ltl: "F({0})"}
  - {text: "Go to [the room where the doctor is].", spans: [rooms], ltl: "F({0})", replies: ["she's in {the}", "{the}", "{name}"]}
  - {text: "Take the samples from [the ward] to the laboratory.", spans: [[ward_a_hall, ward_b_hall]], ltl: "F({0} & F(laboratory))"}
  - {text: "Go to [the imaging room].", spans: [[radiology, mri_room]], ltl: "F({0})"}
  - {text: "Go to [room 1] and then [room 2].", spans: [[ward_a_room_1, ward_b_room_1], [ward_a_room_2, ward_b_room_2]], ltl: "F({0} & F({1}))"}
  - {text: "Go to [the room with four beds].", spans: [[ward_a_room_8, ward_b_room_8]], ltl: "F({0})"}
  - {text: "Go to [the single room] in ward A.", spans: [[ward_a_room_2, ward_a_room_3, ward_a_room_7]], ltl: "F({0})"}
  - {text: "Check on [the patient who called].", spans: [the patient room], ltl: "F({0})"}
  - {text: "Take the wheelchair to [the ward hallway].", spans: [[ward_a_hall, ward_b_hall]], ltl: "F({0})"}
  - {text: "Go to [the room next to the nurse station].", spans: [[ward_a_room_2, ward_a_room_3, ward_b_room_2, ward_b_room_3]], ltl: "F({0})"}
  - {text: "Deliver the blood bags to [the surgical area].", spans: [[pre_op, recovery, scrub_room]], ltl: "F({0})"}
  - {text: "Go to [the room where Mr. Jones is].", spans: [the patient room], ltl: "F({0})", replies: ["he's in {name}", "{name}", "I think {name}"]}
  - {text: "After the pharmacy, go to [the station].", spans: [the nurse station], ltl: "F(pharmacy & F({0}))"}
  - {text: "Go to [the double room] in ward B.", spans: [[ward_b_room_1, ward_b_room_4, ward_b_room_5, ward_b_room_7]], ltl: "F({0})"}
  - {text: "Bring fresh linen to [room 5] and then [room 6].", spans: [[ward_a_room_5, ward_b_room_5], [ward_a_room_6, ward_b_room_6]], ltl: "F({0} & F({1}))"}
  - {text: "Go to [the room where the new patient was admitted].", spans: [the patient room], ltl: "F({0})"}
  - {text: "Avoid [the busy corridor] and go to the chapel.", spans: [[corridor_west, corridor_central, corridor_east]], ltl: "G(!{0}) & F(chapel)"}
  - {text: "Take the tray to [room 8], avoiding the MRI room.", spans: [[ward_a_room_8, ward_b_room_8]], ltl: "F({0}) & G(!mri_room)"}
clear:
  - ["Go to the nurse station of ward A.", "F(ward_a_nurse_station)"]
  - ["Go to room 3 in ward B.", "F(ward_b_room_3)"]
  - ["Collect the samples from room A2 and room A6, then take them to the laboratory, never passing through the MRI room.", "F(ward_a_room_2 & F(laboratory)) & F(ward_a_room_6 & F(laboratory)) & G(!mri_room)"]
  - ["Go to the pharmacy.", "F(pharmacy)"]
  - ["Go to ward A room 3 and then ward B room 5.", "F(ward_a_room_3 & F(ward_b_room_5))"]
  - ["Take the samples to the laboratory, avoiding the MRI room.", "F(laboratory) & G(!mri_room)"]
  - ["Go to radiology without entering the operating theatre.", "F(radiology) & G(!operating_theatre)"]
  - ["Visit the chapel and then come back to the main entrance.", "F(chapel & F(main_entrance))"]
  - ["Go to nurse station B.", "F(ward_b_nurse_station)"]
  - ["Bring the chart from the ward A nurse station to room A7.", "F(ward_a_nurse_station & F(ward_a_room_7))"]
  - ["Go to the cafeteria, then the pharmacy, then the lobby.", "F(cafeteria & F(pharmacy & F(lobby)))"]
  - ["Never enter the operating theatre or the MRI room.", "G(!operating_theatre & !mri_room)"]
  - ["Go to the recovery room through the surgical hall.", "F(surgical_hall & F(recovery))"]
  - ["Go to the emergency department.", "F(emergency)"]
  - ["Visit both nurse stations.", "F(ward_a_nurse_station) & F(ward_b_nurse_station)"]
  - ["Go to room B8 and stay out of the ward A hallway.", "F(ward_b_room_8) & G(!ward_a_hall)"]
  - ["Don't enter the staff room until you have visited the laboratory.", "!staff_room U laboratory"]
  - ["Go to the pre-op room, then the recovery room.", "F(pre_op & F(recovery))"]
  - ["Take the elevator lobby to the chapel.", "F(elevator_lobby & F(chapel))"]
  - ["Go to the x-ray room.", "F(radiology)"]
  - ["Deliver medication to room A1 and room A5 in any order.", "F(ward_a_room_1) & F(ward_a_room_5)"]
  - ["Go to the canteen and wait there.", "F(G(cafeteria))"]
  - ["Visit the scrub room.", "F(scrub_room)"]
  - ["Go to the ER, then radiology.", "F(emergency & F(radiology))"]
  - ["Go to either ward hallway.", "F(ward_a_hall | ward_b_hall)"]
  - ["Go to the four-bed room in ward A.", "F(ward_a_room_8)"]
  - ["Go to the isolation room.", "F(ward_b_room_8)"]
  - ["Bring the prescription from the pharmacy to the ward B nurse station, then return to the lobby.", "F(pharmacy & F(ward_b_nurse_station & F(lobby)))"]
  - ["Go to the prayer room.", "F(chapel)"]
  - ["Visit rooms B1, B2 and B3, in that order.", "F(ward_b_room_1 & F(ward_b_room_2 & F(ward_b_room_3)))"]
preference:
  - {text: "Bring my coffee to [where I usually take my break].", spans: [[staff_room, cafeteria, chapel, lobby]], key: coffee spot, ltl: "F({0})"}
  - {text: "Wait for me at [my usual nurse station].", spans: [the nurse station], key: usual spot, ltl: "F(G({0}))"}
