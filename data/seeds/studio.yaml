# The studio: ONE meeting room, bedroom, bathroom, office and kitchen, so singular references to them are
# clear here; "the room" and references to facts the robot cannot know are still ambiguous.
world: studio
ambiguous:
  - {text: "Go to [the room where I left my phone].", spans: [rooms], ltl: "F({0})", question: "Where did you leave your phone: {options}?", replies: ["I left it in {the}", "{the}", "in {the}, I think"]}
  - {text: "Go to [the room with the sofa].", spans: [[living_room, office, meeting_room]], ltl: "F({0})"}
  - {text: "Go to [the bright room] and then to the kitchen.", spans: [rooms -kitchen], ltl: "F({0} & F(kitchen))"}
  - {text: "Go to [the red room].", spans: [rooms], ltl: "F({0})", question: "There is no red room in the studio. Which room do you mean: {options}?"}
  - {text: "Go to [the room next to the kitchen].", spans: [[living_room, balcony, meeting_room]], ltl: "F({0})"}
  - {text: "Take the plant to [the sunny room].", spans: [[balcony, living_room, kitchen]], ltl: "F({0})"}
  - {text: "Wait in [the room where the guests are].", spans: [[living_room, meeting_room, kitchen, balcony]], ltl: "F(G({0}))", replies: ["they're in {the}", "{the}", "{name}"]}
  - {text: "Go to [the room we painted last week].", spans: [rooms], ltl: "F({0})"}
  - {text: "Go to the bathroom and then [the other room].", spans: [rooms -bathroom], ltl: "F(bathroom & F({0}))"}
  - {text: "Go to [the workspace].", spans: [[office, meeting_room]], ltl: "F({0})"}
  - {text: "Bring the charger to [the room where I'm working today].", spans: [[office, meeting_room, living_room, kitchen]], ltl: "F({0})", replies: ["I'm in {the}", "{the}", "{name} today"]}
  - {text: "Go to [the room] and then to the balcony.", spans: [rooms -balcony], ltl: "F({0} & F(balcony))"}
  - {text: "Head to [the violet space].", spans: [rooms], ltl: "F({0})", question: 'What do you mean by "{span}": {options}?'}
  - {text: "Go to [the room where the client meeting was].", spans: [[meeting_room, office, living_room]], ltl: "F({0})"}
  - {text: "Never enter [the messy room].", spans: [rooms], ltl: "G(!{0})"}
  - {text: "Go to [the room with the good wifi] and wait there.", spans: [rooms], ltl: "F(G({0}))"}
  - {text: "After the kitchen, go to [the room I mentioned].", spans: [rooms -kitchen], ltl: "F(kitchen & F({0}))"}
clear:
  - ["Go to the room that is not the bedroom and not the bathroom, the one where we meet clients.", "F(meeting_room)"]
  - ["Water the plants on the balcony, then go to the kitchen, and finally wait in the living room.", "F(balcony & F(kitchen & F(G(living_room))))"]
  - ["Don't go into the bedroom until you've been to the bathroom.", "!bedroom U bathroom"]
  - ["Go to the meeting room and then the balcony.", "F(meeting_room & F(balcony))"]
  - ["Go to the bathroom, but never enter the bedroom.", "F(bathroom) & G(!bedroom)"]
  - ["Go to the study.", "F(office)"]
  - ["Go to the home office, then the kitchen, then back to the entrance.", "F(office & F(kitchen & F(entrance)))"]
  - ["Visit the terrace.", "F(balcony)"]
  - ["Don't go into the kitchen until you have been to the office.", "!kitchen U office"]
  - ["Go to the bedroom and stay there.", "F(G(bedroom))"]
  - ["Go to the conference room without passing through the kitchen.", "F(meeting_room) & G(!kitchen)"]
  - ["Go to the lounge, then the washroom.", "F(living_room & F(bathroom))"]
  - ["Visit the kitchen and the balcony in any order.", "F(kitchen) & F(balcony)"]
  - ["Go to the bedroom or the bathroom.", "F(bedroom | bathroom)"]
  - ["Go to the client room and wait.", "F(G(meeting_room))"]
  - ["After checking the balcony, go to the bedroom.", "F(balcony & F(bedroom))"]
  - ["Stay out of the bathroom.", "G(!bathroom)"]
  - ["Go to the kitchenette and then the meeting room, avoiding the home office.", "F(kitchen & F(meeting_room)) & G(!office)"]
  - ["Go to every room in the studio.", "F(living_room) & F(kitchen) & F(balcony) & F(bedroom) & F(bathroom) & F(office) & F(meeting_room)"]
  - ["Go to the green room.", "F(meeting_room)"]
  - ["Go to the blue room and then the green room.", "F(bedroom & F(meeting_room))"]
  - ["Go to the living room and then stay in the living room or the kitchen.", "F(living_room & G(living_room | kitchen))"]
  - ["Go to the sleeping room.", "F(bedroom)"]
  - ["Go to the big room.", "F(living_room)"]
  - ["Take the laundry from the bathroom to the bedroom.", "F(bathroom & F(bedroom))"]
  - ["Go out to the deck and come back inside to the kitchen.", "F(balcony & F(kitchen))"]
preference:
  - {text: "Put the blanket in [the room I like the most].", spans: [rooms], key: favourite room, ltl: "F({0})"}
  - {text: "Go to [where I like to work] and wait.", spans: [[office, meeting_room, living_room, kitchen, balcony]], key: workspace, ltl: "F(G({0}))"}
