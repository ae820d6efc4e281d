# Places that a goal can be labelled with: rooms and spots in homes, offices,
# shops, workshops, farms, schools and hospitals.
# Written from general knowledge for a benchmark the reasoner was never tuned on.
# Each entry: name (split key, unique across concept files), label, synonyms,
# purpose, facts (read after "The <position> goal is the <label>."), and 4 missions,
# at least 3 of them indirect (no word of the label or synonyms).

# ---- home ----
- name: laundry room
  label: laundry room
  synonyms: [utility room, wash room]
  purpose: where clothes are washed
  facts:
    - "The washing machine and the dryer are there."
    - "Dirty clothes are taken there to be cleaned."
  instructions:
    - "Take these dirty socks to where they will be cleaned."
    - "Go where the tumble dryer is spinning."
    - "The football kit is caked in mud, so carry it to where clothes get scrubbed."
    - "Go to the laundry room."

- name: kitchen
  label: kitchen
  synonyms: [kitchenette, galley]
  purpose: where meals are prepared
  facts:
    - "The stove, the oven and the sink are there."
    - "Meals are prepared there."
  instructions:
    - "Head to where dinner is bubbling on the stove."
    - "These dirty plates belong by the sink next to the oven; go there."
    - "Dad is making pancakes; go where he is flipping them."
    - "Please make your way to the kitchen."

- name: pantry
  label: pantry
  synonyms: [larder, food store]
  purpose: where dry goods and tins are kept
  facts:
    - "Tins, flour and dry goods are kept there."
    - "It is usually cool and dark."
  instructions:
    - "We need another tin of beans; go where the dry goods are kept."
    - "Find the little walk-in cupboard where the cereal and rice are stocked."
    - "Put these new bags of pasta away on the shelves with the tinned tomatoes and flour."
    - "Your destination is the pantry."

- name: bathroom
  label: bathroom
  synonyms: [shower room, washroom]
  purpose: where you bathe and brush your teeth
  facts:
    - "The tub, the basin and the toilet are there."
    - "It is where teeth are brushed at night."
  instructions:
    - "Go where the family brushes their teeth before bed."
    - "The tub needs scrubbing, so head to where it is."
    - "Drop this new toothpaste off by the basin and the mirror."
    - "Navigate to the bathroom."

- name: bedroom
  label: bedroom
  synonyms: [bedchamber, sleeping quarters]
  purpose: where you sleep at night
  facts:
    - "The bed and a chest of drawers are there."
    - "It is where you sleep at night."
  instructions:
    - "Head in to where Mum curls up under the duvet at night."
    - "Lucy's fresh pyjamas should go wherever she spends the night; head there."
    - "Make your way to the spot with the double mattress and the nightstand."
    - "Head to the bedroom, please."

- name: living room
  label: living room
  synonyms: [lounge, sitting room]
  purpose: where the family relaxes together
  facts:
    - "The sofa and the television are there."
    - "Guests are often entertained there."
  instructions:
    - "Go where the family watches telly on the sofa."
    - "Movie night is starting on the big couch, so join the family there."
    - "After dinner the guests relax in the armchairs; join them there."
    - "Make your way to the living room."

- name: dining room
  label: dining room
  synonyms: [dining area, eating area]
  purpose: where meals are eaten at the table
  facts:
    - "The big table and its chairs are there."
    - "The family gathers there for dinner."
  instructions:
    - "Could you head to where the family sits down together for Sunday lunch at the big table?"
    - "Set out the napkins where supper is served."
    - "The guests are halfway through their meal and want more gravy; hurry to them."
    - "Take yourself to the dining room."

- name: garage
  label: garage
  synonyms: [carport, car shed]
  purpose: where the family vehicle is parked
  facts:
    - "The family vehicle is parked there overnight."
    - "Bikes and tools are often stored there too."
  instructions:
    - "Could you check the spot where Dad parks the family hatchback at night?"
    - "Find the space behind the big roll-up door where the vehicle is kept."
    - "Drop the winter tyres off next to the parked minivan."
    - "The garage is where you need to be."

- name: front door
  label: front door
  synonyms: [entrance, main door]
  purpose: where visitors come in
  facts:
    - "Visitors knock or ring the bell there."
    - "It usually has a letterbox and a doormat."
  instructions:
    - "Someone is knocking; go where visitors come into the house."
    - "Guests ring the bell to be let in; wait for them there."
    - "The pizza courier is about to arrive, so wait for him where he will knock."
    - "Go to the front door."

- name: garden shed
  label: garden shed
  synonyms: [tool shed, potting shed]
  purpose: storing garden equipment
  facts:
    - "Spades, trowels and the wheelbarrow are kept there."
    - "It is a small wooden hut outdoors."
  instructions:
    - "Grab a spade: head to the spot where it lives with the wheelbarrow."
    - "Put the trowel back in the little wooden hut by the hedge."
    - "The seed packets and the hedge trimmers wait out the winter in one spot; go there."
    - "Get over to the garden shed."

- name: nursery
  label: nursery
  synonyms: [baby room, cot room]
  purpose: where the baby sleeps
  facts:
    - "The crib and the changing table are there."
    - "It is often painted in soft colours."
  instructions:
    - "Tiptoe over to where the infant naps in her crib."
    - "The little one needs a fresh nappy, so hurry to where she sleeps."
    - "The newborn is crying for her lullaby, so head to her crib."
    - "Find the nursery and wait there."

- name: home office
  label: home office
  synonyms: [study, work room]
  purpose: where someone does desk work at home
  facts:
    - "A desk, a computer and a chair are there."
    - "It is kept quiet for working."
  instructions:
    - "Dad does his job from his computer at the house; find him there."
    - "Mum is on a video call in her quiet den with the desk; bring her coffee there."
    - "Find the quiet corner with the desk and the bookshelves where Mum pays the bills."
    - "I'd like you to go to the home office."

- name: attic
  label: attic
  synonyms: [loft, garret]
  purpose: storing things under the roof
  facts:
    - "It is the space just under the roof."
    - "Old suitcases and decorations are stored there."
  instructions:
    - "Put these Christmas decorations away under the roof with the old suitcases."
    - "Scoot over to the space beneath the rafters where old boxes gather dust."
    - "Grandma's trunk of old photos sits under the eaves; go and find it."
    - "Head up to the attic."

- name: basement
  label: basement
  synonyms: [cellar, undercroft]
  purpose: storage below ground
  facts:
    - "It lies below ground level."
    - "The boiler and old paint tins are often there."
  instructions:
    - "Go below ground where the boiler rumbles."
    - "Take these jars of jam down the steps to the cool space beneath the house."
    - "Go down to where the wine racks and the old bikes are kept beneath the house."
    - "Your destination is the basement."

- name: balcony
  label: balcony
  synonyms: [terrace, veranda]
  purpose: sitting outside a flat
  facts:
    - "It juts out from the wall of a flat."
    - "Potted plants and a small table often stand there."
  instructions:
    - "Step out of the flat to the little table overlooking the street."
    - "Take this washing out to dry over the railing high above the street."
    - "Go where Dad keeps his potted herbs in the open air outside the flat."
    - "Walk over to the balcony."

- name: walk-in closet
  label: walk-in closet
  synonyms: [wardrobe, clothes closet]
  purpose: where clothes hang
  facts:
    - "Coats and dresses hang there on rails."
    - "Shoes are lined up on its shelves."
  instructions:
    - "Show me where the dresses and coats hang."
    - "These ironed shirts need hanging up with the rest of Mum's outfits; go there."
    - "Find the little space full of hangers and shoe shelves."
    - "Navigate to the walk-in closet."

# ---- office ----
- name: reception desk
  label: reception desk
  synonyms: [front desk, reception]
  purpose: where visitors check in
  facts:
    - "Visitors sign in there."
    - "The receptionist answers the phone there."
  instructions:
    - "Every visitor signs in on arrival at the office; head to that spot."
    - "A guest has just come in; go where they will be handed a visitor badge."
    - "Arrivals are greeted at a counter by the entrance; hand this parcel in there."
    - "Please go to the reception desk."

- name: meeting room
  label: meeting room
  synonyms: [conference room, boardroom]
  purpose: where teams hold meetings
  facts:
    - "A long table and a projector are there."
    - "Teams gather there for meetings."
  instructions:
    - "The weekly briefing is about to start around the long table; join the team."
    - "Head to where the slides are being projected for the quarterly review."
    - "The clients are coming at ten, and the discussion will be held around the big table; go there."
    - "Take yourself to the meeting room."

- name: copy room
  label: copy room
  synonyms: [print room, photocopier area]
  purpose: where documents are duplicated
  facts:
    - "The big photocopier is there."
    - "Stacks of paper are stored there."
  instructions:
    - "Pop over to where the machine that duplicates documents hums."
    - "These handouts need fifty duplicates before the meeting; hurry to the spot where they get made."
    - "Look for the big scanning-and-duplicating machine and go to it."
    - "The copy room is where you need to be."

- name: server room
  label: server room
  synonyms: [data centre, machine room]
  purpose: housing the computer servers
  facts:
    - "Racks of humming computers are there."
    - "It is kept cool by air conditioning."
  instructions:
    - "Your next stop is where the humming racks of computers that run the network live."
    - "The internet is down for the whole office; go where the network hardware is."
    - "Head into the chilly, noisy space full of blinking cabinets."
    - "Get over to the server room."

- name: mailroom
  label: mailroom
  synonyms: [post room, mail room]
  purpose: where letters and parcels are sorted
  facts:
    - "Letters and parcels are sorted there."
    - "Each team has a pigeonhole there."
  instructions:
    - "Nip down to where the parcels and letters for the office are sorted."
    - "Take this outgoing envelope to where the pigeonholes are."
    - "The courier's packages get sorted every morning; go where that happens."
    - "Head to the mailroom, please."

- name: supply closet
  label: supply closet
  synonyms: [stationery cupboard, storeroom]
  purpose: storing office supplies
  facts:
    - "Spare pens, paper and staples are kept there."
    - "It is usually a small cupboard with shelves."
  instructions:
    - "We have run out of printer paper, so fetch more from where the spare reams and pens are kept."
    - "Find the little space where the sticky notes and envelopes are stocked."
    - "Head for where the office keeps its extra staples and folders."
    - "Find the supply closet and wait there."

# ---- shop ----
- name: checkout
  label: checkout
  synonyms: [till, cash desk]
  purpose: where shoppers pay
  facts:
    - "Shoppers pay for their goods there."
    - "Each item is scanned there."
  instructions:
    - "It is time to pay for the groceries; go and queue up to do it."
    - "With the trolley full, make for the spot where items are scanned and paid for."
    - "The queue forms there at the end of every shopping trip; go and join it."
    - "Head to the checkout."

- name: fitting room
  label: fitting room
  synonyms: [changing room, try-on booth]
  purpose: trying on clothes
  facts:
    - "Shoppers try on clothes there."
    - "It has curtains and a mirror."
  instructions:
    - "Mia wants to slip into these jeans to check the size before buying; lead her to the spot for that."
    - "Take these dresses to the curtained cubicles with mirrors."
    - "Before buying a jacket, customers check how it looks on them in private; go and find that spot."
    - "Your next stop is the fitting room."

- name: bakery counter
  label: bakery counter
  synonyms: [bread counter, bakery]
  purpose: selling fresh loaves
  facts:
    - "Fresh loaves and pastries are sold there."
    - "It smells of warm dough."
  instructions:
    - "Pick up some croissants and fresh loaves from wherever the shop sells them."
    - "Head to the spot in the supermarket that smells of warm pastries."
    - "We need a sourdough loaf, so go where it is sold."
    - "Walk over to the bakery counter."

- name: customer service desk
  label: customer service desk
  synonyms: [help desk, returns counter]
  purpose: handling refunds and complaints
  facts:
    - "Refunds and exchanges are handled there."
    - "Shoppers go there with complaints."
  instructions:
    - "This toaster is broken; go where the shop gives refunds and exchanges."
    - "Shoppers with complaints are sent to one spot in the store; go there."
    - "The receipt shows a wrong price, so head to where staff sort out problems for shoppers."
    - "I'd like you to go to the customer service desk."

- name: loading bay
  label: loading bay
  synonyms: [goods entrance, unloading area]
  purpose: where lorries are unloaded
  facts:
    - "Lorries are unloaded there."
    - "Pallets of stock are moved in from there."
  instructions:
    - "Wander over to where the lorries pull up to drop off stock."
    - "The new shipment of shelving has arrived; head to where the trucks empty their trailers."
    - "Find the wide roller shutter where suppliers hand over crates of stock."
    - "Navigate to the loading bay."

# ---- workshop ----
- name: workbench
  label: workbench
  synonyms: [work table, bench]
  purpose: building and fixing things
  facts:
    - "A vice is clamped to its edge."
    - "Woodworking projects are built there."
  instructions:
    - "Off you go to where the vice is clamped and projects get built."
    - "Grandpa wants to glue and clamp this broken chair leg; meet him at his sawing and sanding spot."
    - "Find the sturdy surface covered in sawdust and offcuts."
    - "Make your way to the workbench."

- name: paint booth
  label: paint booth
  synonyms: [spray booth, paint shop]
  purpose: spraying a finish onto cars and parts
  facts:
    - "Cars and parts are spray-painted there."
    - "Fans pull the fumes away."
  instructions:
    - "Find the spot where the cars get a fresh coat of colour."
    - "This primed bumper still needs its glossy finish, so make for the ventilated enclosure where it gets one."
    - "Head into the enclosed space with extractor fans where the lacquer goes on."
    - "Go to the paint booth."

# ---- farm ----
- name: compost heap
  label: compost heap
  synonyms: [compost pile, compost bin]
  purpose: turning scraps into soil
  facts:
    - "Kitchen scraps rot down there into soil."
    - "Worms help break it down."
  instructions:
    - "Take these potato peelings where they will rot into soil."
    - "Could you go to where the grass clippings and apple cores turn into mulch?"
    - "Those eggshells should feed the worms, so leave them among the rotting scraps."
    - "Take yourself to the compost heap."

- name: chicken coop
  label: chicken coop
  synonyms: [hen house, henhouse]
  purpose: housing poultry
  facts:
    - "The hens roost and lay eggs there."
    - "It is locked at night to keep foxes out."
  instructions:
    - "Go where the eggs are laid each morning."
    - "Take this corn to where the clucking birds sleep."
    - "Shut the foxes out: go where the poultry roost at night."
    - "Off you go to the chicken coop."

- name: barn
  label: barn
  synonyms: [hay barn, farm building]
  purpose: storing fodder and machinery
  facts:
    - "Hay bales and the tractor are kept there."
    - "It is a large wooden farm building."
  instructions:
    - "Trot over to where the tractor and the bales are kept out of the rain."
    - "Locate the big red shed full of straw bales."
    - "The pitchfork belongs with the stacked winter fodder; return it there."
    - "The barn is where you need to be."

- name: stable
  label: stable
  synonyms: [horse stall, livery]
  purpose: housing horses
  facts:
    - "Horses sleep there in stalls."
    - "It smells of straw and saddle leather."
  instructions:
    - "Go where the ponies sleep."
    - "The mare is being groomed for her ride; bring her saddle to her."
    - "The riders tack up there before a hack; go and meet them."
    - "Get over to the stable."

- name: vegetable patch
  label: vegetable patch
  synonyms: [vegetable garden, kitchen garden]
  purpose: growing vegetables
  facts:
    - "Carrots, beans and lettuces grow there."
    - "It needs weeding and watering."
  instructions:
    - "Your next stop is where the carrots and lettuces are growing."
    - "Pick some runner beans: go where they are climbing their canes."
    - "Head to the dug rows of soil where Grandpa grows his potatoes."
    - "Your destination is the vegetable patch."

- name: pigsty
  label: pigsty
  synonyms: [pig pen, hog pen]
  purpose: housing pigs
  facts:
    - "Pigs wallow in the mud there."
    - "It is fenced to keep the animals in."
  instructions:
    - "Off you go to where the porkers wallow in the mud."
    - "The sows are squealing for their swill; feed them where they live."
    - "The farmer's grunting swine live there; go and see them."
    - "Find the pigsty and wait there."

- name: greenhouse
  label: greenhouse
  synonyms: [glasshouse, hothouse]
  purpose: growing plants under glass
  facts:
    - "Its clear walls trap warmth from the sun."
    - "Tomatoes and seedlings grow there."
  instructions:
    - "Amble over to where the tomato seedlings grow warm behind clear panes."
    - "These young chilli plants need a warm, humid shelter to sprout in; carry them there."
    - "Head to where the vines ripen indoors, protected from frost."
    - "Walk over to the greenhouse."

- name: orchard
  label: orchard
  synonyms: [apple orchard, fruit garden]
  purpose: growing fruit trees
  facts:
    - "Rows of apple and pear trees grow there."
    - "Its crop is picked in autumn."
  instructions:
    - "Wander over to where the pear and plum trees stand in rows."
    - "Take this picking basket to where the ripe cherries hang from the branches."
    - "Head for the grove that turns white with blossom every spring."
    - "Your next stop is the orchard."

- name: milking parlour
  label: milking parlour
  synonyms: [milking shed, dairy]
  purpose: where cows are milked
  facts:
    - "Cows are milked there twice a day."
    - "The milk is pumped from there into a chilled tank."
  instructions:
    - "At dawn the herd comes in to have their udders emptied; go where that happens."
    - "The cows are hooked up to the machines twice a day; be there with this clean steel pail."
    - "Find the spot on the farm that fills the big churns every morning."
    - "Please go to the milking parlour."

# ---- school ----
- name: classroom
  label: classroom
  synonyms: [schoolroom, teaching room]
  purpose: where lessons are taught
  facts:
    - "Pupils sit there at desks facing the whiteboard."
    - "Lessons are taught there."
  instructions:
    - "Go where the pupils sit at desks for their lessons."
    - "Take these marked exercise books to where Year 4 has maths."
    - "Go and stand among the rows of little desks facing the whiteboard."
    - "Head to the classroom, please."

- name: school library
  label: school library
  synonyms: [library, reading room]
  purpose: borrowing books
  facts:
    - "Shelves of books line its walls."
    - "It is kept quiet for study."
  instructions:
    - "Go where pupils borrow books."
    - "This novel is overdue, so hand it back among the shelves of storybooks."
    - "Head to the quiet place where children browse shelves of novels."
    - "Navigate to the school library."

- name: gym
  label: gym
  synonyms: [gymnasium, sports hall]
  purpose: PE lessons and exercise
  facts:
    - "PE lessons are held there."
    - "Climbing ropes and mats are kept there."
  instructions:
    - "Climbing ropes and mats are set out for PE; make your way there."
    - "PE has started indoors and the class is short of a basketball; go and supply one."
    - "Head for the big echoing space with wall bars and a sprung surface."
    - "Off you go to the gym."

- name: cafeteria
  label: cafeteria
  synonyms: [canteen, lunch hall]
  purpose: where pupils eat their midday meal
  facts:
    - "Pupils queue there with trays at midday."
    - "Hot meals are served there."
  instructions:
    - "Can you find where the pupils queue with trays for their midday meal?"
    - "Head to where the dinner ladies serve chips and beans at noon."
    - "The bell has gone for the meal break and the pupils are eating together; join them."
    - "I'd like you to go to the cafeteria."

- name: playground
  label: playground
  synonyms: [play area, schoolyard]
  purpose: where children run around at break
  facts:
    - "Children run around there at break time."
    - "It often has a climbing frame."
  instructions:
    - "Scamper out to where the children run around during recess."
    - "It is break time and the kids are waiting outside for their football; go out to them."
    - "Head to the tarmac with the hopscotch squares and the climbing frame."
    - "Go to the playground."

- name: staff room
  label: staff room
  synonyms: [teachers lounge, common room]
  purpose: where teachers rest between lessons
  facts:
    - "Teachers drink coffee there between lessons."
    - "Pupils are not usually allowed in."
  instructions:
    - "I'd like you to go where the school's educators take their coffee break between lessons."
    - "Mrs Patel's colleagues relax together at lunchtime; find them and hand over her card."
    - "Head to the spot pupils may not enter, where the kettle and the marking piles are."
    - "Make your way to the staff room."

- name: science lab
  label: science lab
  synonyms: [laboratory, chemistry lab]
  purpose: doing experiments
  facts:
    - "Pupils do experiments there."
    - "It has test tubes, sinks and gas taps."
  instructions:
    - "Show me where the pupils do experiments with test tubes and burners."
    - "Take these safety goggles to where the Bunsen burners are."
    - "The class is growing crystals and mixing solutions; join them."
    - "Take yourself to the science lab."

- name: art room
  label: art room
  synonyms: [art studio, craft room]
  purpose: painting and making things
  facts:
    - "Easels, paints and clay are kept there."
    - "Pupils paint and draw there."
  instructions:
    - "Pop over to where the children paint and make clay models."
    - "The easels are missing their brushes and watercolours; bring these to them."
    - "Head to the messy place where pupils make collages and pottery."
    - "Get over to the art room."

# ---- hospital ----
- name: waiting room
  label: waiting room
  synonyms: [waiting area, lobby]
  purpose: where patients sit before appointments
  facts:
    - "Patients sit there until they are called."
    - "Old magazines are often left there."
  instructions:
    - "Go and sit with the patients until the doctor calls their names."
    - "Find the rows of chairs with the old magazines at the clinic."
    - "A toddler is bored before her appointment; go and keep her company where the families sit."
    - "The waiting room is where you need to be."

- name: pharmacy
  label: pharmacy
  synonyms: [chemist, dispensary]
  purpose: where medicines are handed out
  facts:
    - "Prescriptions are filled there."
    - "A pharmacist gives advice on medicines there."
  instructions:
    - "Take this prescription to where the pills are handed out."
    - "Go where you would pick up cough syrup and painkillers."
    - "Head to the counter where the medicines are counted out."
    - "Your next stop is the pharmacy."

- name: x-ray room
  label: x-ray room
  synonyms: [radiology, imaging suite]
  purpose: taking pictures of bones
  facts:
    - "Pictures of bones are taken there."
    - "Staff wear lead aprons there."
  instructions:
    - "Go where they take pictures of broken bones."
    - "Take this patient's chart to where a scan will show if her wrist is fractured."
    - "Head to where the staff put on lead aprons before a scan."
    - "Find the x-ray room and wait there."

- name: operating theatre
  label: operating theatre
  synonyms: [operating room, surgery]
  purpose: where operations are carried out
  facts:
    - "Surgeons carry out operations there."
    - "It is kept very clean and brightly lit."
  instructions:
    - "Please go where the doctors cut patients open under anaesthetic."
    - "An appendix removal is about to begin and these sterile gowns are needed there; hurry."
    - "Head to where the masked team stands around the patient under the big lamps."
    - "Your destination is the operating theatre."

# ---- public spaces ----
- name: bus stop
  label: bus stop
  synonyms: [bus shelter, coach stop]
  purpose: waiting for public transport
  facts:
    - "Passengers are picked up there."
    - "A timetable is usually posted there."
  instructions:
    - "Grab a spot in the queue for the number 12 into town."
    - "Head to where the commuters queue for their ride to the city."
    - "Grandma is waiting for public transport; bring this umbrella to her there."
    - "Walk over to the bus stop."

- name: lost and found
  label: lost and found
  synonyms: [lost property, found items desk]
  purpose: keeping misplaced things for their owners
  facts:
    - "Forgotten things are kept there until claimed."
    - "Owners go there to look for missing belongings."
  instructions:
    - "Someone dropped a glove in the corridor; take it where misplaced things are collected."
    - "Forgotten umbrellas and scarves wait for their owners in one spot; head there."
    - "Head to where you would ask after a wallet you mislaid."
    - "Please go to the lost and found."

- name: coat check
  label: coat check
  synonyms: [cloakroom, coat room]
  purpose: where visitors leave their jackets
  facts:
    - "Visitors hand in their jackets there."
    - "You get a numbered ticket to claim your things back."
  instructions:
    - "On arrival visitors hand in their jackets somewhere; find it."
    - "Take these wet anoraks to where guests leave their outerwear."
    - "Head to where the attendant gives you a numbered ticket for your jacket."
    - "Off you go to the coat check."
