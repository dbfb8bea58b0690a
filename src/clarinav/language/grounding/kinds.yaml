# Kinds of places people name by what they are or what they are for, and the words of map names that say a
# place is of that kind (clarinav.language.grounding.kinds reads this file; docs/grounding.md, "Places named
# by their kind").
#
# Per kind:
#   say:     what people call a place of this kind ("the hotel", "the place to stay"); the kind's own key is
#            said too. Words are compared after the grounder's normalisation (lower case, singular,
#            American spelling), so "centre" = "center", "hotels" = "hotel".
#   names:   words or runs of words of a name that make a place of this kind ("Holiday Inn Express" -> inn,
#            "Marriott" -> a hotel brand). A run must appear in the name as written, in order.
#   weak:    name words that only hint at the kind (a "Commons" may be a dining hall or a study space): a
#            place with only such a hint is asked about, never grounded.
#   broader: kinds this kind is one of: a burger restaurant is a restaurant, so "the restaurant" offers it.
# Written for general places and brands of North American and British maps; no map of the data sets was
# consulted for it.

motel:
  say: [motel, motor inn, motor lodge, motor hotel]
  names: [motel, motor inn, motor lodge, motor hotel, motel 6, super 8, red roof, econo lodge, travelodge]
  broader: [hotel]
hotel:
  say: [hotel, inn, lodging, lodge, accommodation, place to stay, hostel, resort, guesthouse, guest house, b and b, bed and breakfast, bnb]
  names: [hotel, inn, inn and suite, all suite, suite hotel, lodge, hostel, resort, guesthouse, guest house, bed and breakfast, marriott, hilton, hyatt, sheraton, westin, radisson, ramada, days inn, super 8, motel 6, best western, comfort inn, quality inn, sleep inn, hampton, doubletree, embassy suites, homewood, holiday inn, crowne plaza, intercontinental, four seasons, ritz carlton, fairfield, residence inn, springhill, la quinta, extended stay, candlewood, staybridge, wyndham, kimpton, loews, premier inn, novotel, ibis, mercure, sofitel, hotel indigo, aloft, moxy, hostelling]
  weak: [courtyard, plaza, suite]
apartment:
  say: [apartment, apartment building, flat, condo, condominium, apartment complex, residence, housing]
  names: [apartment, apartments, apt, flat, condominium, condo, lofts, residences, tower apartments, housing]
  weak: [terrace, court, manor, village, loft]
dorm:
  say: [dorm, dormitory, residence hall, hall of residence, student housing, residence, res hall, student residence, halls]
  names: [residence hall, dormitory, dorm, res hall, student housing, student residence, hall of residence, residential college, student apartments]
  broader: [apartment]
bank:
  say: [bank, credit union, bank branch, savings bank]
  names: [bank, atm, credit union, savings, federal credit, chase, wells fargo, bank of america, citibank, citi, pnc, us bank, td bank, capital one, hsbc, barclays, santander, regions, truist, fifth third, key bank, keybank, bmo, huntington, ally, citizens bank, navy federal, first national, trust, lloyds, natwest, halifax, scotiabank, rbc, cibc, desjardins]
atm:
  say: [atm, cash machine, cashpoint, cash point, money machine, atm machine]
  names: [atm, cash machine, cashpoint]
  broader: [bank]
pharmacy:
  say: [pharmacy, drugstore, drug store, chemist, chemists, apothecary, place to get medicine, prescription counter]
  names: [pharmacy, drug, drugs, chemist, apothecary, walgreens, cvs, rite aid, duane reade, boots, rx, apotheke, apotheek, farmacia, pharmacie, apteka, drogerie]
  weak: [superdrug]
grocery:
  say: [grocery store, grocery, grocer, supermarket, market, food store, grocery shop, food market, groceries]
  names: [grocery, grocer, supermarket, supermarkt, supermarche, supermercado, supermercato, lebensmittel, epicerie, alimentation, market, marketplace, food mart, kroger, safeway, publix, whole foods, trader joe, aldi, lidl, albertsons, wegmans, costco, sam club, meijer, heb, h e b, food lion, stop and shop, winco, tesco, sainsbury, asda, morrisons, waitrose, fresh market, piggly wiggly, ralphs, vons, harris teeter, hy vee, fred meyer]
  weak: [mart, fresh]
convenience:
  say: [convenience store, corner shop, corner store, bodega, mini mart, minimart, quick stop, 24 hour store]
  names: [convenience, 7 eleven, 7 11, circle k, wawa, sheetz, quickstop, mini mart, minimart, bodega, corner store, food mart, am pm, ampm, spar, co op]
  weak: [mart]
  broader: [grocery]
gas station:
  say: [gas station, petrol station, filling station, service station, gas, fuel station, garage for gas]
  names: [gas, petrol, fuel, filling station, service station, charging station, ev charging, charging point, shell, exxon, mobil, chevron, bp, texaco, sunoco, valero, marathon, arco, citgo, phillips 66, conoco, speedway, esso, gulf]
restaurant:
  say: [restaurant, place to eat, eatery, food place, somewhere to eat, dining spot, bistro, brasserie, food, lunch place, dinner place]
  names: [chili, applebee, tgi friday, olive garden, cheesecake factory, p f chang, buffalo wild wings, ruby tuesday, cracker barrel, panera, nando, wagamama, pizza express, texas roadhouse, red robin, bj restaurant, yard house, california pizza kitchen, noodles and company, restaurant, ristorante, trattoria, bistro, brasserie, eatery, kitchen, grill, grille, diner, cafe, tavern, steakhouse, chophouse, bar and grill, cantina, taqueria, pizzeria, osteria, brewpub, gastropub, dining, canteen]
fast food:
  say: [fast food, fast food place, fast food restaurant, drive thru, drive through, takeout, takeaway]
  names: [mcdonald, burger king, wendy, taco bell, kfc, popeyes, chick fil a, subway, arby, sonic, jack in the box, carl jr, hardee, in n out, whataburger, five guys, shake shack, culver, dairy queen, panda express, chipotle, qdoba, jimmy john, jersey mike, firehouse sub, wingstop, raising cane, white castle, del taco, el pollo loco, zaxby, bojangles, checkers, steak n shake, smashburger]
  broader: [restaurant]
burger:
  say: [burger place, burger joint, burger restaurant, burger, hamburger place, burger bar, burger shop]
  names: [burger, burgers, hamburger, mcdonald, burger king, wendy, five guys, shake shack, in n out, whataburger, smashburger, culver, white castle, carl jr, hardee, jack in the box, sonic, steak n shake, fatburger, red robin, habit burger, burgerfi]
  broader: [restaurant, fast food]
pizza:
  say: [pizza place, pizzeria, pizza joint, pizza, pizza shop, pizza restaurant]
  names: [pizza, pizzeria, domino, papa john, little caesar, pizza hut, sbarro, marco, mod pizza, blaze pizza, pieology, papa murphy]
  broader: [restaurant]
sandwich:
  say: [sandwich shop, sandwich place, sub shop, deli, sandwich, sub place, hoagie shop]
  names: [sandwich, sandwiches, sub, subs, deli, delicatessen, hoagie, subway, jimmy john, jersey mike, firehouse sub, potbelly, quiznos, jason deli, which wich, pret, panera]
  broader: [restaurant]
mexican:
  say: [mexican place, mexican restaurant, taco place, taco shop, taqueria, burrito place, tex mex, taco stand, tacos]
  names: [taco, tacos, taqueria, burrito, cantina, mexican, tex mex, chipotle, qdoba, taco bell, del taco, moe, baja, tortilla, el pollo loco, tequila, mexicana]
  broader: [restaurant]
chinese:
  say: [chinese place, chinese restaurant, chinese food, chinese takeout, dim sum place]
  names: [chinese, panda express, wok, dim sum, dumpling, szechuan, sichuan, hunan, canton, peking, mandarin, noodle]
  broader: [restaurant]
asian:
  say: [asian place, asian restaurant, sushi place, sushi bar, ramen place, noodle bar, noodle place, thai place, pho place, sushi, ramen, thai restaurant, japanese restaurant, korean restaurant, vietnamese restaurant, indian restaurant, curry house, indian place]
  names: [sushi, ramen, noodle, noodles, thai, pho, japanese, korean, vietnamese, teriyaki, hibachi, bento, poke, udon, curry, tandoori, masala, indian, wok, asian, bbq korean]
  broader: [restaurant]
italian:
  say: [italian place, italian restaurant, pasta place, trattoria]
  names: [italian, ristorante, trattoria, osteria, pasta, olive garden, carrabba, maggiano, buca di beppo]
  broader: [restaurant]
seafood:
  say: [seafood place, seafood restaurant, fish place, fish restaurant, crab shack, oyster bar, fish and chips, chippy, chip shop, fish house, lobster place]
  names: [seafood, fish, crab, lobster, oyster, shrimp, clam, chippy, chips, red lobster, fish house, poke]
  broader: [restaurant]
steakhouse:
  say: [steakhouse, steak house, steak place, chophouse, bbq place, barbecue place, barbecue joint, smokehouse]
  names: [steakhouse, steak, chophouse, bbq, barbecue, smokehouse, texas roadhouse, outback, longhorn, ruth chris, capital grille]
  broader: [restaurant]
chicken:
  say: [chicken place, chicken joint, fried chicken place, wing place, wings place]
  names: [chicken, kfc, popeyes, chick fil a, raising cane, wingstop, zaxby, bojangles, el pollo loco, nando]
  broader: [restaurant, fast food]
diner:
  say: [diner, breakfast place, brunch place, pancake house, waffle house, greasy spoon, caff]
  names: [diner, pancake, waffle, ihop, denny, waffle house, cracker barrel, breakfast, brunch, bob evans, perkins]
  broader: [restaurant]
cafe:
  say: [cafe, coffee shop, coffee place, coffeehouse, coffee house, coffee, espresso bar, tea room, tea shop, coffee bar, coffee stand, coffee spot]
  names: [cafe, coffee, coffeehouse, espresso, roasters, roastery, starbucks, dunkin, peet, tim hortons, costa, caribou, dutch bros, blue bottle, tea, teahouse, caffe]
  broader: [restaurant]
bakery:
  say: [bakery, bakeshop, bake shop, pastry shop, patisserie, donut shop, doughnut shop, cupcake shop, bagel shop, bread shop]
  names: [bakery, backerei, backstube, panaderia, panetteria, bakkerij, bakeshop, bake, bakehouse, patisserie, pastry, donut, doughnut, cupcake, bagel, bread, krispy kreme, dunkin, boulangerie, cinnabon, pretzel, auntie anne]
  broader: [restaurant]
juice bar:
  say: [juice bar, smoothie place, smoothie shop, juice place, juice shop, smoothie bar, juice]
  names: [juice, juices, smoothie, smoothies, jamba, smoothie king, tropical smoothie, robeks, booster juice, pressed juice]
  broader: [restaurant]
dessert:
  say: [ice cream place, ice cream shop, ice cream parlor, dessert place, froyo place, frozen yogurt place, gelato place, sweet shop, candy store]
  names: [ice cream, creamery, gelato, gelateria, frozen yogurt, froyo, yogurt, dessert, sweets, candy, confectionery, baskin robbins, cold stone, dairy queen, ben and jerry, haagen dazs, sweet, chocolate, fudge, rita]
  broader: [restaurant]
bar:
  say: [bar, pub, tavern, saloon, brewery, taproom, beer garden, wine bar, cocktail bar, lounge bar, watering hole, sports bar, brewpub, alehouse, drinks place, place for a drink]
  names: [bar, pub, tavern, saloon, brewery, brewing, brewhouse, brew house, bierhaus, beer hall, taproom, tap room, taphouse, beer garden, alehouse, ale house, wine bar, cocktail, speakeasy, gastropub, brewpub, inn pub, arms, tap]
dining hall:
  say: [dining hall, dining commons, cafeteria, canteen, mess hall, refectory, dining center, food hall, student dining, caf, lunchroom, lunch room, dining room, buttery]
  names: [dining hall, dining commons, dining center, dining centre, dining, cafeteria, canteen, refectory, mess hall, food hall, eatery, commissary, lunchroom]
  broader: [restaurant]
food court:
  say: [food court, food hall, eating area, dining area, food area]
  names: [food court, food hall, eatery, dining area]
  broader: [restaurant]
gym:
  say: [gym, gymnasium, fitness center, fitness centre, health club, workout place, rec center, recreation center, recreational center, recreational facility, rec facility, recreation facility, athletic center, sports center, leisure center, fitness club, weight room, rec, wellness center, rec centre]
  names: [gym, gymnasium, fitness, recreation, recreational sports, recreational center, recreational facility, rec sports, rec center, athletic center, athletics center, sports center, leisure center, health club, wellness center, crossfit, planet fitness, la fitness, gold gym, anytime fitness, equinox, ymca, ywca, 24 hour fitness, orangetheory, field house, fieldhouse, natatorium]
pool:
  say: [pool, swimming pool, natatorium, aquatic center, aquatics center, swim center, lido, baths, swimming baths, leisure pool]
  names: [pool, swimming, swim, aquatic, aquatics, natatorium, lido, water park, splash]
stadium:
  say: [stadium, arena, ballpark, ball park, field, sports ground, coliseum, colosseum, bowl, pitch, ice rink, rink]
  names: [stadium, arena, ballpark, field, coliseum, colosseum, bowl, park stadium, dome, rink, speedway, velodrome, pitch, track]
library:
  say: [library, public library, book place, reading room, learning commons, study space]
  names: [library, libraries, learning commons, reading room, bibliotheque, athenaeum, archive, archives, media center]
bookstore:
  say: [bookstore, bookshop, book store, book shop, bookseller, booksellers, campus store, college store]
  names: [book, books, bookstore, bookshop, bookseller, booksellers, barnes and noble, waterstones, borders, powell, half price books, university store, campus store, college store, student store, university bookstore, co op bookstore]
newsstand:
  say: [newsstand, news stand, newsagent, newsagents, newsstand kiosk, magazine stand, kiosk for newspapers, paper shop, news shop, newspaper stand]
  names: [news, newsstand, newsagent, newspaper, magazine, magazines, periodicals, relay, wh smith, whsmith, press]
  broader: [shop]
kiosk:
  say: [kiosk, booth, cart]
  names: [kiosk, booth, cart]
shop:
  say: [shop, store, retailer, boutique, outlet, shops, shopping]
  names: [shop, store, boutique, outlet, emporium, mart, retail, retailer]
department store:
  say: [department store, big box store, big store]
  names: [department store, macy, nordstrom, jcpenney, jc penney, kohl, dillard, bloomingdale, neiman marcus, saks, target, walmart, sears, belk, john lewis, marks and spencer, debenhams, selfridges, harrods, costco, ikea]
  broader: [shop]
clothing store:
  say: [clothing store, clothes shop, clothes store, clothing shop, apparel store, fashion store, boutique, outfitter, shoe store, shoe shop]
  names: [clothing, clothes, apparel, fashion, boutique, outfitter, outfitters, wear, shoe, shoes, footwear, gap, old navy, h and m, h m, zara, uniqlo, forever 21, banana republic, american eagle, abercrombie, hollister, tj maxx, marshalls, ross, nordstrom rack, foot locker, famous footwear, payless, primark, next, victoria secret, lululemon, nike, adidas]
  broader: [shop]
electronics store:
  say: [electronics store, electronics shop, phone store, phone shop, computer store, tech store, mobile phone shop, cell phone store, gadget shop]
  names: [electronics, electronic, apple store, apple, samsung, microsoft store, best buy, verizon, at and t, t mobile, sprint, radioshack, game stop, gamestop, micro center, currys, wireless, mobile, phone, cellular, computer, computers, tech]
  broader: [shop]
hardware store:
  say: [hardware store, hardware shop, home improvement store, diy store, home store, tool shop, lumber yard, builders merchant]
  names: [hardware, home improvement, home depot, lowe, ace hardware, true value, menards, lumber, tools, b and q, homebase, diy]
  broader: [shop]
sporting goods:
  say: [sporting goods store, sports store, sports shop, sporting goods, outdoor store, camping store, bike shop]
  names: [sporting goods, sports, sport, outdoor, outdoors, rei, dick sporting, academy sports, bass pro, cabela, decathlon, big 5, bike, cycle, cycles]
  broader: [shop]
toy store:
  say: [toy store, toy shop, toys, game store, games shop, hobby shop]
  names: [toy, toys, game, games, hobby, lego, build a bear, toys r us, gamestop, hamleys]
  broader: [shop]
florist:
  say: [florist, flower shop, flower store, garden center, nursery for plants]
  names: [florist, flower, flowers, floral, blooms, garden center, garden centre, greenhouse, nursery]
  broader: [shop]
pet store:
  say: [pet store, pet shop, pet supply store, pet supplies store, pet food store]
  names: [pet, pets, petco, petsmart, pet supplies]
  broader: [shop]
liquor store:
  say: [liquor store, off licence, off license, bottle shop, wine shop, wine store, package store, offie]
  names: [liquor, liquors, wine, wines, spirits, beer and wine, bottle shop, off licence, total wine, bevmo, package store]
  broader: [shop]
hair salon:
  say: [salon, hair salon, barber, barbershop, barber shop, hairdresser, hairdressers, nail salon, nail bar, beauty salon, spa, day spa, hair place, haircut place, massage place]
  names: [salon, hair, barber, barbershop, hairdresser, hairdressers, nails, nail, spa, supercuts, great clips, sport clips, massage, wax, blowout, cuts, hair studio]
  broader: [shop]
cosmetics:
  say: [makeup store, cosmetics store, cosmetics shop, beauty store, beauty shop, makeup shop, perfume shop, perfumery, beauty supply, skincare store]
  names: [cosmetics, makeup, beauty, sephora, ulta, lush, mac cosmetics, bath and body works, perfume, perfumery, fragrance, fragrances, skincare, kiehl, sally beauty, the body shop, superdrug, boots]
  broader: [shop]
jewelry:
  say: [jewelry store, jeweler, jewelry shop, jewellers, watch shop]
  names: [jewelry, jeweler, jewelers, jewels, diamond, diamonds, kay, zales, jared, pandora, tiffany, watch, watches]
  broader: [shop]
optician:
  say: [optician, eye doctor, optometrist, eyeglass store, glasses shop, sunglasses store, sunglass shop]
  names: [optical, optician, optometry, optometrist, eye, eyes, vision, eyewear, glasses, sunglass, sunglasses, lenscrafters, specsavers, warby parker]
  broader: [shop]
mall:
  say: [mall, shopping mall, shopping center, shopping centre, plaza, arcade, galleria, outlet mall, strip mall, retail park]
  names: [mall, shopping center, shopping centre, galleria, arcade, outlets, outlet mall, town center, town centre, shopping plaza, retail park]
post office:
  say: [post office, mail center, mailroom, mail room, postal office, mail drop, post, place to mail a letter, postal service]
  names: [post office, postal, postamt, bureau de poste, oficina de correos, usps, mail, royal mail, mailroom, mail room, mail center]
  weak: [ups store, ups, fedex, dhl, shipping, ship center, pack and ship, parcel]
shipping store:
  say: [shipping store, shipping center, shipping place, pack and ship, courier, courier office, parcel shop, parcel service, place to ship a package, place to mail a package, shipping]
  names: [shipping, ship center, pack and ship, parcel, courier, packaging, ups store, ups, fedex, dhl, mail boxes]
print shop:
  say: [print shop, copy shop, copy center, printing place, print center, printer]
  names: [print, printing, copy, copies, fedex office, kinko, staples, office depot, officemax, ship center]
  broader: [shop]
office supply:
  say: [office supply store, office supplies, stationery store, stationer, stationery shop]
  names: [office supply, office supplies, staples, office depot, officemax, stationery, stationer, paper]
  broader: [shop]
hospital:
  say: [hospital, medical center, medical centre, infirmary, er, emergency room, a and e, emergency department, emergency, trauma center]
  names: [hospital, krankenhaus, klinikum, hopital, ospedale, ziekenhuis, medical center, medical centre, infirmary, health system, general hospital, memorial hospital, childrens hospital, emergency, trauma, er]
clinic:
  say: [clinic, doctor, doctors, doctor office, doctors office, medical office, health center, health centre, urgent care, walk in clinic, gp, surgery, health clinic, student health, infirmary, medical clinic, physician]
  names: [clinic, urgent care, immediate care, express care, convenient care, health center, health centre, medical clinic, medical group, family medicine, practice, physicians, health services, wellness, minuteclinic, walk in, gp, surgery, infirmary]
dentist:
  say: [dentist, dental office, dental clinic, dentists, orthodontist, dental surgery]
  names: [dental, dentist, dentistry, orthodontics, orthodontist, smile, smiles, teeth, dds]
  broader: [clinic]
church:
  say: [church, chapel, cathedral, place of worship, mosque, synagogue, temple, basilica, parish, kirk, meeting house, shrine, oratory, abbey, minster]
  names: [church, chapel, cathedral, basilica, parish, mosque, masjid, synagogue, temple, shul, kirk, meeting house, abbey, minster, shrine, oratory, tabernacle, congregation, fellowship, ministries, gurdwara, mandir]
school:
  say: [school, elementary school, primary school, high school, middle school, academy, grade school, secondary school]
  names: [school, elementary, primary school, high school, middle school, academy, secondary school]
daycare:
  say: [daycare, day care, childcare, child care, creche, nursery school, preschool, kindergarten, childcare center, daycare center, kids club]
  names: [daycare, day care, childcare, child care, creche, nursery school, preschool, pre school, kindergarten, montessori, bright horizons, kindercare, learning center, child development center]
university:
  say: [university, college, campus, uni]
  names: [university, college, institute, polytechnic, univ]
academic building:
  say: [classroom building, lecture hall, academic building, teaching building, science building, engineering building, classrooms, lecture theater, lecture theatre]
  names: [lecture hall, academic, classroom, classrooms, science, sciences, engineering, humanities, arts and sciences, school of, faculty of, department of, institute, laboratory, laboratories]
lab:
  say: [lab, laboratory, research lab, research center, research building]
  names: [lab, laboratory, laboratories, labs, research, research center]
admissions:
  say: [admissions, admissions office, admission office, admitting, registration, patient registration, check in desk for patients, welcome center, visitor center, visitors center, visitor centre, tourist information, tourist office, registrar, enrollment office, student services]
  names: [admissions, admission, admitting, patient registration, registration, welcome center, welcome centre, visitor center, visitors center, visitor centre, visitor information, tourist information, registrar, enrollment, enrolment, student services, one stop]
information:
  say: [info desk, information desk, information, info, help desk, information counter, info booth, information booth, guest services, customer service, concierge, helpdesk, inquiries, enquiries, service desk, front desk, reception, reception desk, lost and found]
  names: [information, info, help desk, helpdesk, guest services, customer service, customer services, concierge, inquiries, enquiries, service desk, front desk, reception, guest relations, visitor services, lost and found, ask me]
security:
  say: [security, security checkpoint, checkpoint, screening, security check, security screening, tsa, security line, passport control, customs, border control, immigration]
  names: [security, checkpoint, screening, tsa, precheck, passport control, customs, border control, immigration, inspection]
police:
  say: [police, police station, cops, police department, police office, sheriff, sheriff office, precinct, station house, campus police, public safety, security office]
  names: [police, sheriff, precinct, constabulary, public safety, law enforcement, safety office, department of public safety, pd]
fire station:
  say: [fire station, firehouse, fire house, fire department, fire hall]
  names: [fire station, firehouse, fire house, fire department, fire hall, fire rescue, engine company, ladder company]
city hall:
  say: [city hall, town hall, municipal building, council offices, courthouse, court, county building, civic center, government building, dmv]
  names: [city hall, town hall, municipal, council, courthouse, court house, county, civic center, civic centre, government, dmv, department of motor vehicles, federal building, state building, capitol]
museum:
  say: [museum, gallery, art museum, art gallery, exhibit, exhibition, science center, history museum, planetarium, observatory]
  names: [museum, gallery, galleries, exhibition, exhibit, science center, planetarium, observatory, historical society, heritage center, art institute, moma, smithsonian]
planetarium:
  say: [planetarium, observatory, star theater, dome theater, space theater]
  names: [planetarium, observatory, star theater, space theater, astronomy, space center, dome theater]
  broader: [museum]
theater:
  say: [theater, theatre, playhouse, concert hall, opera house, performing arts center, arts center, auditorium, music hall, amphitheater, venue, concert venue, stage]
  names: [theater, theatre, playhouse, concert hall, opera, opera house, performing arts, arts center, auditorium, music hall, amphitheater, amphitheatre, symphony, philharmonic, ballet, stage, pavilion]
cinema:
  say: [cinema, movie theater, movie theatre, movies, pictures, multiplex, movie house, flicks, film theater, movie place, cineplex]
  names: [cinema, cinemas, kino, cine, movie, movies, cineplex, multiplex, amc, regal, cinemark, odeon, vue, imax, picturehouse, film, drive in]
  broader: [theater]
zoo:
  say: [zoo, aquarium, wildlife park, safari park, petting zoo]
  names: [zoo, zoological, aquarium, wildlife, safari, sea life, sealife, animal park]
park:
  say: [park, playground, garden, gardens, botanical garden, common, recreation ground, commons, open space, lawn, quad, square, plaza, nature reserve, trail, dog park]
  weak: [commons, square, plaza, green]
  names: [park, playground, garden, gardens, botanical, arboretum, recreation ground, nature reserve, nature preserve, quad, quadrangle, lawn, meadow, trail, greenway]
playground:
  say: [playground, play area, play park, jungle gym, tot lot]
  names: [playground, play area, play park, tot lot, playscape]
  broader: [park]
beach:
  say: [beach, waterfront, boardwalk, pier, marina, harbor, harbour, boat launch, dock, wharf, quay, seafront, promenade]
  names: [beach, boardwalk, pier, marina, harbor, harbour, boat launch, dock, docks, wharf, quay, landing, seafront, promenade, jetty]
parking:
  say: [parking lot, car park, parking garage, parking, parking deck, parking structure, garage, parking area, lot, parking ramp, multi storey, car lot]
  names: [car park, parkhaus, tiefgarage, parkplatz, garage, lot, deck, parking structure, parking lot, parking garage, parking deck, parking ramp, park and ride, parkade, valet parking]
  weak: [parking]
bus stop:
  say: [bus stop, bus, stop, shuttle stop, bus shelter, tram stop, streetcar stop, transit stop, shuttle, bus bay]
  names: [bus, stop, shuttle, tram, streetcar, trolley, transit, bus bay]
bus station:
  say: [bus station, bus terminal, bus depot, coach station, transit center, bus interchange]
  names: [bus station, bus terminal, bus depot, coach station, transit center, greyhound, megabus, trailways, flixbus, national express]
train station:
  say: [train station, railway station, station, subway station, metro station, underground station, tube station, light rail, railroad station, train, subway, metro, tube, people mover, airport train, tram, monorail, skytrain]
  weak: [terminal, metro, underground]
  names: [station, bahnhof, hauptbahnhof, gare, estacion, stazione, rail, railway, railroad, train, people mover, monorail, skytrain, amtrak, light rail, commuter rail, transit center, union station, central station, depot]
airport:
  say: [airport, airfield, airstrip, aerodrome, terminal]
  weak: [terminal, concourse]
  names: [airport, airfield, airstrip, aerodrome, international airport, regional airport]
gate:
  say: [gate, departure gate, boarding gate, gates, concourse, departure lounge]
  names: [gate, gates, concourse, boarding, departure, departures, pier]
baggage:
  say: [baggage claim, baggage, bag claim, luggage claim, carousel, baggage carousel]
  names: [baggage, bag claim, luggage claim, carousel, claim]
left luggage:
  say: [left luggage, luggage storage, luggage lockers, lockers, bag storage, baggage storage, luggage room]
  names: [left luggage, luggage storage, locker, lockers, bag storage, baggage storage]
check in:
  say: [check in, check in desk, check in counter, ticket counter, ticketing, bag drop, ticket desk, ticket office, box office]
  names: [check in, ticket, tickets, ticketing, bag drop, box office, ticket office]
car rental:
  say: [car rental, rental car, rental car center, car hire, rental counter, rental cars, rent a car, car rental center, rentals, rental car place, car rental place]
  names: [car rental, rental car, rent a car, car hire, hertz, avis, enterprise, budget, alamo, national car, dollar, thrifty, sixt, europcar, zipcar, rental]
taxi:
  say: [taxi stand, taxi rank, cab stand, taxi, cab, rideshare, ride share, uber, lyft, pickup area, pick up area, drop off, taxi queue]
  names: [taxi, taxis, cab, cabs, rideshare, ride share, ground transportation, pickup, pick up, drop off, uber, lyft]
ferry:
  say: [ferry, ferry terminal, ferry dock, boat, water taxi, ferry landing, ferry port]
  names: [ferry, ferries, water taxi, boat, ferry terminal, port, cruise]
lounge:
  say: [lounge, airport lounge, vip lounge, club lounge, members lounge, first class lounge, business lounge]
  names: [lounge, club, admirals club, sky club, united club, centurion, priority pass, salon]
  weak: [lobby, waiting room, waiting area, rest area, break room]
restroom:
  say: [restroom, bathroom, toilet, toilets, washroom, lavatory, loo, wc, restrooms, mens room, ladies room, gents, ladies, public toilet, comfort station, water closet, powder room]
  names: [restroom, restrooms, bathroom, bathrooms, toilet, toilets, washroom, washrooms, lavatory, lavatories, wc, loo, mens room, womens room, ladies, gents, comfort station, family restroom]
nursing room:
  say: [nursing room, lactation room, mothers room, baby changing, changing room, baby care room, family room]
  names: [nursing, lactation, mothers room, mother room, baby care, baby changing, family room]
prayer room:
  say: [prayer room, chapel, meditation room, quiet room, interfaith room, multi faith room, reflection room]
  names: [prayer, meditation, interfaith, multi faith, multifaith, quiet room, reflection, chapel, sanctuary]
elevator:
  say: [elevator, lift, lifts, elevators, escalator, escalators, stairs, stairway, staircase, stairwell]
  names: [elevator, elevators, lift, lifts, escalator, escalators, stairs, stairway, staircase, stairwell]
entrance:
  say: [entrance, entry, main entrance, front door, exit, way in, way out, doors, lobby, foyer, gatehouse, main gate]
  names: [entrance, entry, exit, door, doors, gate, gatehouse, portal, lobby, foyer, atrium, vestibule]
office:
  say: [office, offices, headquarters, hq, main office, front office, management office, leasing office]
  names: [office, offices, headquarters, hq, management, leasing, executive, corporate]
administration:
  say: [administration, admin, admin building, administration building, admin office, administrative office, administration office, admin block, administration block]
  names: [administration, admin, administrative]
  broader: [office]
conference:
  say: [conference room, meeting room, boardroom, board room, conference center, convention center, meeting space, event space, event hall, ballroom, banquet hall, function room]
  names: [conference, meeting, boardroom, board room, convention, convention center, expo, event, events, ballroom, banquet, function room, summit]
student center:
  say: [student center, student union, student centre, union, campus center, student hub, student life center, commons]
  names: [student center, student union, student centre, union, campus center, student life, university center, student activities]
  weak: [hub, commons]
factory:
  say: [factory, plant, mill, works, manufacturing plant, production floor, assembly line, shop floor, production hall, assembly hall, assembly, foundry, workshop, machine shop, fabrication shop, fab]
  names: [power station, pumping station, power plant, substation, factory, plant, mill, manufacturing, production, assembly, foundry, workshop, machine shop, fabrication, fab, shop floor, press shop, paint shop, welding, forge, refinery, cannery, bottling]
warehouse:
  say: [warehouse, storage, store room, stockroom, depot, distribution center, fulfillment center, storehouse, loading dock, loading bay, dock, shipping and receiving, receiving, shipping dock, stores]
  names: [warehouse, storage, stockroom, depot, distribution, fulfillment, fulfilment, logistics, storehouse, loading dock, loading bay, receiving, dispatch, inventory]
data center:
  say: [data center, server room, server farm, computer room, it room, network room, data hall]
  names: [data center, data centre, server, servers, data hall, computing, network operations, noc, it]
staff canteen:
  say: [cafeteria, canteen, lunchroom, staff canteen, coffee point, mess]
  names: [cafeteria, canteen, lunchroom, mess, dining]
  # a kitchen or a break room is where staff may eat, not a cafeteria: "the cafeteria" for one is asked about
  weak: [kitchen, kitchenette, pantry, galley, break room]
kitchen:
  say: [kitchen, kitchenette, galley, cooking area, pantry]
  names: [kitchen, kitchenette, galley]
emergency:
  say: [er, emergency room, emergency department, emergency, a and e, accident and emergency, ed, trauma center, casualty, triage, trauma bay, emergency ward]
  names: [emergency, er, trauma, accident and emergency, casualty, triage]
intensive care:
  say: [icu, intensive care, intensive care unit, critical care, sicu, micu, ccu]
  names: [icu, intensive care, critical care, sicu, micu, ccu]
neonatal care:
  say: [nicu, neonatal icu, neonatal intensive care, special care nursery, picu, pediatric icu]
  names: [nicu, neonatal, picu, special care nursery]
  broader: [intensive care]
maternity:
  say: [maternity, maternity ward, labor and delivery, delivery room, birthing center, obstetrics, women's center, womens center, l and d]
  names: [maternity, labor and delivery, labour and delivery, obstetrics, birthing, birth center, women and infant, womens, newborn, mother baby, postpartum]
pediatrics:
  say: [pediatrics, pediatric ward, children ward, childrens ward, kids ward, pediatric unit, peds]
  names: [pediatric, pediatrics, childrens hospital]
surgery:
  say: [surgery, operating room, operating theater, operating theatre, or, surgical ward, surgical unit, surgery center, pre op, post op, recovery room, pacu, post anesthesia care, post anaesthesia care, surgical recovery]
  names: [surgery, surgical, operating, pre op, post op, perioperative, post anesthesia, post anaesthesia, pacu, recovery room]
radiology:
  say: [radiology, imaging, x ray, x ray department, mri, ct scan, ct, ultrasound, scan room, radiology department, imaging center]
  names: [radiology, imaging, x ray, xray, mri, ct scan, ultrasound, sonography, mammography, nuclear medicine]
cardiology:
  say: [cardiology, heart clinic, heart center, cardiac unit, cardiac, heart unit, cath lab]
  names: [cardiology, cardiac, heart, vascular, cath lab, cardiovascular]
oncology:
  say: [oncology, cancer center, cancer ward, cancer clinic, chemo, chemotherapy, infusion center]
  names: [oncology, cancer, chemotherapy, infusion, tumor]
physical therapy:
  say: [physical therapy, physiotherapy, physio, pt, rehab, rehabilitation, rehab center, therapy gym, occupational therapy]
  names: [physical therapy, physiotherapy, rehab, rehabilitation, occupational therapy, therapy]
dialysis:
  say: [dialysis, dialysis center, dialysis unit, renal unit, kidney center]
  names: [dialysis, renal, kidney, nephrology]
psychiatry:
  say: [psychiatric ward, psych ward, mental health unit, behavioral health, psychiatry, mental health center]
  names: [psychiatric, psychiatry, behavioral health, mental health, psych]
blood lab:
  say: [blood draw, blood draw station, blood test, phlebotomy, lab draw, blood lab]
  names: [blood draw, lab draw, phlebotomy, blood, specimen collection]
  broader: [lab]
waiting room:
  say: [waiting room, waiting area, waiting lounge, reception area, lobby]
  names: [waiting, waiting room, waiting area]
  weak: [lobby, reception]
laundry:
  say: [laundry, laundromat, dry cleaner, dry cleaners, cleaners, launderette, wash house]
  names: [laundry, laundromat, launderette, dry clean, dry cleaner, dry cleaners, cleaners, wash and fold, washateria]
auto service:
  say: [car wash, mechanic, auto shop, garage, auto repair, tire shop, body shop, car dealer, dealership, auto parts store, car repair, oil change, oil change place, tyre shop, auto parts]
  names: [car wash, auto, automotive, mechanic, tire, tires, body shop, repair, collision, dealership, motors, jiffy lube, midas, pep boys, autozone, o reilly, napa, car care, lube, service center]
community center:
  say: [community center, community centre, rec hall, village hall, civic hall, senior center, youth center, community hall, neighborhood center]
  names: [community center, community centre, community hall, village hall, senior center, youth center, neighborhood center, civic hall, community]
clubhouse:
  say: [clubhouse, club house, amenity room, party room, common room, residents lounge, rec room, recreation room, game room, games room]
  names: [clubhouse, club house, amenity, party room, common room, residents lounge, rec room, recreation room, game room, games room]
cemetery:
  say: [cemetery, graveyard, churchyard, burial ground, memorial park, columbarium]
  names: [cemetery, graveyard, churchyard, burial, columbarium, mausoleum]
landmark:
  say: [monument, memorial, statue, fountain, clock tower, tower, landmark, obelisk, arch]
  weak: [tower]
  names: [monument, statue, fountain, clock tower, obelisk, arch, landmark, bell tower]
sports facility:
  say: [tennis court, basketball court, court, sports field, soccer field, football field, baseball field, track, running track, golf course, driving range, bowling alley, skate park, climbing wall, field]
  names: [tennis, basketball, soccer, football, baseball, softball, golf, driving range, bowling, skate, climbing, rink, velodrome]
vitamin store:
  say: [vitamin store, vitamin shop, supplement store, supplements store, supplement shop, nutrition store, health food store, health store]
  names: [vitamin, vitamins, supplement, supplements, nutrition, health food, protein]
  broader: [shop]
craft store:
  say: [craft store, crafts store, craft shop, art supply store, art supplies, fabric store, hobby store, yarn shop]
  names: [craft, crafts, art supply, art supplies, fabric, fabrics, yarn, hobby, sewing]
  broader: [shop]
furniture store:
  say: [furniture store, furniture shop, mattress store, home goods store, homeware store, home decor store, bed store]
  names: [furniture, furnishings, mattress, mattresses, sofa, sofas, home decor, homeware, homewares, home goods, interiors, bedding]
  broader: [shop]
urgent care:
  say: [urgent care, walk in clinic, urgent care center, minute clinic, immediate care]
  names: [urgent care, immediate care, walk in, express care, convenient care, minuteclinic]
  broader: [clinic]
currency exchange:
  say: [currency exchange, money exchange, exchange bureau, bureau de change, foreign exchange, forex, money changer]
  names: [currency exchange, currency, bureau de change, foreign exchange, forex, money exchange, exchange bureau]
key cutting:
  say: [key cutting, key cutter, key shop, locksmith, shoe repair, key cutting place, cobbler]
  names: [key cutting, keys cut, locksmith, locksmiths, shoe repair, cobbler, heel bar]
  broader: [shop]
bike share:
  say: [bike share, bike dock, bike rack, bike station, cycle hire, bike rental, scooter dock, bike share station]
  names: [bike share, bikeshare, bike dock, cycle hire, bike rental, bicycle rental, bike station, docking station]
coworking:
  say: [coworking space, coworking, co working space, shared office, workspace, hot desk, business center, business centre]
  names: [coworking, co working, shared office, business center, business centre, serviced office, flex office]
self storage:
  say: [self storage, storage units, storage facility, storage unit, mini storage]
  names: [self storage, storage units, mini storage, storage facility]
gastroenterology:
  say: [gi, gi lab, gi clinic, endoscopy, endoscopy suite, gastroenterology, digestive health, colonoscopy, gi unit]
  names: [gastroenterology, endoscopy, digestive, gastrointestinal, colonoscopy, gi lab, gi unit, hepatology]
first aid:
  say: [first aid, first aid station, first aid room, first aid post, sick bay, nurse station, nurses station, nurse office, nurses office, medical station, medical room]
  names: [first aid, first aid station, first aid post, sick bay, nurse station, nurses station, nurse office, medical station, medical room]
paint store:
  say: [paint store, paint shop, paint supply store, decorating store, decorator centre, decorators merchant]
  names: [paint, paints, paint store, decorating, decorator centre, decorator center, coatings]
  broader: [shop]
veterinarian:
  say: [vet, vets, veterinarian, veterinary clinic, vet clinic, animal hospital, animal clinic, pet hospital, vet office]
  names: [veterinary, veterinarian, vet, vets, animal hospital, animal clinic, pet hospital, animal medical center]
discount store:
  say: [dollar store, pound shop, pound store, discount store, variety store, 99 cent store, dollar shop, bargain store, euro shop]
  names: [dollar store, 99 cent, discount, bargain, bargains, variety store, pound shop, euro shop]
  broader: [shop]
sleep center:
  say: [sleep lab, sleep center, sleep centre, sleep clinic, sleep study, sleep disorders center]
  names: [sleep, sleep lab, sleep disorders, sleep medicine]
morgue:
  say: [morgue, mortuary, funeral home, funeral parlor, funeral parlour, crematorium]
  names: [morgue, mortuary, funeral, crematorium, crematory, decedent affairs]
kebab:
  say: [kebab shop, kebab place, kebab house, kebab, shawarma place, falafel place, gyro place, doner shop, doner place, kebab van]
  names: [kebab, kebabs, doner, shawarma, falafel, gyro, gyros, souvlaki, halal grill]
  broader: [restaurant, fast food]
betting shop:
  say: [bookies, bookie, bookmaker, bookmakers, betting shop, betting office, bookmakers shop]
  names: [bookmaker, bookmakers, betting, bookies]
  broader: [shop]
thrift store:
  say: [thrift store, thrift shop, charity shop, second hand shop, secondhand store, second hand store, op shop, consignment store, consignment shop, resale shop]
  names: [thrift, charity shop, second hand, secondhand, consignment, resale, pre loved]
  broader: [shop]
