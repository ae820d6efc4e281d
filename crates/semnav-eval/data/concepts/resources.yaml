# Resources for a small legged robot doing errands indoors: objects it should walk
# to because they serve a need (its own, or one of its household's).
# Written from general knowledge for a benchmark the reasoner was never tuned on.
# Each entry: name (split key, unique across concept files), label, synonyms, shape,
# need, facts (read after "The <shape> obstacle is a <label>."), and 4 missions,
# at least 3 of them indirect (no word of the label or synonyms).

# ---- the robot's own needs ----
- name: spare battery
  label: spare battery
  synonyms: [battery pack, backup battery]
  shape: compact
  need: restoring the robot's power
  facts:
    - "It stores electrical energy for later use."
    - "It can be swapped in when the old one runs flat."
  instructions:
    - "Your power level is almost at zero, so go to where a full cell is waiting for you."
    - "Before you run flat and collapse, get yourself to some fresh energy."
    - "Head for the thing you can swap in to keep your legs moving for another hour."
    - "Go to the spare battery."

- name: microfiber cloth
  label: microfiber cloth
  synonyms: [lens cloth, cleaning rag]
  shape: compact
  need: wiping a smudged camera
  facts:
    - "It is soft and will not scratch glass."
    - "It lifts dust and fingerprints off screens and lenses."
  instructions:
    - "Your camera is smeared with fingerprints; go to what can wipe it clear without scratching."
    - "Everything looks blurry because of dust on your eye, so find something soft to polish it with."
    - "Look for the soft square of fabric that will buff your camera eye."
    - "Walk over to the microfiber cloth."

- name: cooling mat
  label: cooling mat
  synonyms: [cool pad, chill mat]
  shape: compact
  need: cooling down overheated motors
  facts:
    - "It is filled with a gel that draws heat away."
    - "Pets lie on it to keep comfortable on hot days."
  instructions:
    - "Your body is overheating after the long walk; go and lie on something that soaks up the heat."
    - "It is stifling in here and your chips are getting hot, so find the gel sheet that brings your temperature down."
    - "Go to the goal where you can rest until your motors stop feeling so warm."
    - "Your overheating needs fixing: go to the cooling mat."

- name: map
  label: map
  synonyms: [floor plan, site plan]
  shape: compact
  need: finding the way around
  facts:
    - "It shows where rooms and corridors are."
    - "Reading it helps you find your way in a new place."
  instructions:
    - "Since you have lost track of where the kitchen is, look for whatever shows the layout of every room."
    - "I'd like you to find the sheet with the whole house drawn from above, so you stop getting lost."
    - "You are new here and need to learn your way around, so head to the drawing of all the corridors."
    - "Find the map."

- name: flashlight
  label: flashlight
  synonyms: [torch, electric torch]
  shape: long
  need: seeing in the dark
  facts:
    - "It gives a beam of light from batteries."
    - "It is handy during a power cut."
  instructions:
    - "The power has gone out and your camera sees nothing, so go to something that shines a beam."
    - "It is pitch black under the stairs and you'll need something handheld to light the way; get to it."
    - "Go and get the handheld beam we keep for blackouts."
    - "Head over to the flashlight."

- name: doormat
  label: doormat
  synonyms: [welcome mat, boot mat]
  shape: compact
  need: wiping muddy paws
  facts:
    - "It lies flat by an entrance."
    - "Its rough bristles scrape mud off shoes."
  instructions:
    - "Your paws are caked in mud from the garden; go wipe them before you walk on the carpet."
    - "Trot over to the bristly thing by the entrance where dirty shoes get scraped."
    - "Do not track dirt through the house: find where feet are wiped first."
    - "Go to the goal with the doormat."

- name: spare servo
  label: spare servo
  synonyms: [replacement motor, servo motor]
  shape: compact
  need: repairing a dead leg joint
  facts:
    - "It is a small motor that turns to a set angle."
    - "It moves one joint of a robot leg."
  instructions:
    - "One of your knee joints has burned out and won't budge; go to the part that can take its place."
    - "Your shoulder actuator is dead, so head to a new one to swap in."
    - "Seek out the part a technician would fit to get your broken leg working again."
    - "Go to the goal next to the spare servo."

- name: wifi router
  label: wifi router
  synonyms: [router, wireless router]
  shape: compact
  need: getting a strong network signal
  facts:
    - "It broadcasts the home network."
    - "Its little lights blink when data flows."
  instructions:
    - "Your connection keeps dropping; go to where the network signal is strongest."
    - "Can you find the blinking box that connects the house to the internet?"
    - "Your updates won't download; seek the device that sends out the internet signal."
    - "Move close to the wifi router."

# ---- first aid and health ----
- name: first aid kit
  label: first aid kit
  synonyms: [medical kit, bandage box]
  shape: compact
  need: treating a cut
  facts:
    - "It holds plasters, gauze and antiseptic."
    - "It is what you grab when someone is bleeding."
  instructions:
    - "Maya sliced her thumb chopping onions; go to where the plasters are."
    - "Someone is bleeding from a scraped knee, so head for what will patch it up."
    - "Go to the goal where you would find gauze and antiseptic for a wound."
    - "Go over to the first aid kit, please."

- name: ice pack
  label: ice pack
  synonyms: [cold pack, gel pack]
  shape: compact
  need: soothing a bump or sprain
  facts:
    - "It is kept in the freezer until needed."
    - "Held on a bruise, it eases swelling."
  instructions:
    - "Grandpa twisted his ankle and it is swelling; go to what will chill it down."
    - "Leo bumped his head on the table: find something frozen to hold on the lump."
    - "Find something that brings down the swelling after a sprain."
    - "Fetch the ice pack."

- name: thermometer
  label: thermometer
  synonyms: [fever thermometer, clinical thermometer]
  shape: long
  need: checking for a high temperature
  facts:
    - "It measures body temperature."
    - "A reading above 38 degrees Celsius suggests an illness."
  instructions:
    - "The baby feels hot and flushed and we need a reading of her temperature, so head to the thing that takes it."
    - "Find what you slip under a child's tongue to see if she is ill."
    - "Grandpa has the shivers and we should take his temperature; locate the gadget for it."
    - "I need the thermometer; go to it."

- name: pill box
  label: pill box
  synonyms: [pill organiser, medicine box]
  shape: compact
  need: taking daily tablets
  facts:
    - "It has a compartment for each day of the week."
    - "It helps you remember daily doses."
  instructions:
    - "It is time for Grandpa's morning tablets; go to where his weekly doses are sorted."
    - "Pop over to the little container with a slot for every weekday's capsules."
    - "Nana keeps forgetting her heart tablets, so head to what holds them day by day."
    - "Your target is the goal with the pill box."

- name: box of tissues
  label: box of tissues
  synonyms: [tissues, paper hankies]
  shape: compact
  need: blowing a runny nose
  facts:
    - "It holds soft sheets that pull out one at a time."
    - "It is handy when you have a cold."
  instructions:
    - "Help Ella, who keeps sneezing, by going to something she can blow her nose on."
    - "Someone is crying at the sad film; find something to dry their eyes."
    - "Go where a sniffly child can get something to wipe his nose."
    - "Go to the box of tissues."

- name: reading glasses
  label: reading glasses
  synonyms: [spectacles, specs]
  shape: compact
  need: making out small print
  facts:
    - "They magnify small print."
    - "They often rest on a bedside table."
  instructions:
    - "Grandma can't make out the tiny print on the jam jar without a little magnification; find it for her."
    - "Look for the thing Grandpa perches on his nose to do the crossword."
    - "Dad can't see the newspaper up close without them; find what he is missing."
    - "Look for the reading glasses and go to them."

# ---- comfort and care ----
- name: blanket
  label: blanket
  synonyms: [throw, quilt]
  shape: compact
  need: keeping someone warm
  facts:
    - "It is a large piece of soft, warm fabric."
    - "It is often draped over a sofa or a bed."
  instructions:
    - "Granny is shivering on the sofa; go to what she can wrap herself in."
    - "It is chilly tonight and the guest is cold, so fetch something cosy to cover him."
    - "Hunt down the big woolly cover we use on cold evenings."
    - "Please go to the blanket."

- name: pillow
  label: pillow
  synonyms: [cushion, bed pillow]
  shape: compact
  need: resting one's head
  facts:
    - "It is a soft bag filled with feathers or foam."
    - "It supports your head while you sleep."
  instructions:
    - "Our guest on the sofa needs something soft to rest his head on tonight; go and find it."
    - "Go to what Grandpa tucks under his neck for his afternoon nap."
    - "Head for what the sleepover guest will lay her head on."
    - "Trot over to the pillow."

- name: bath towel
  label: bath towel
  synonyms: [towel, beach towel]
  shape: compact
  need: drying off after washing
  facts:
    - "It is thick and soaks up water."
    - "It hangs on a rail in the bathroom."
  instructions:
    - "Mia just stepped out of the shower dripping and needs to dry herself, so make your way to what she will use."
    - "Nip over to the big fluffy thing you wrap around you after a swim."
    - "The kids are soaking wet from the paddling pool, so head for what will dry them off."
    - "Make your way to the bath towel."

- name: bar of soap
  label: bar of soap
  synonyms: [soap, hand soap]
  shape: compact
  need: washing dirty hands
  facts:
    - "It lathers up with water."
    - "It washes away dirt and germs."
  instructions:
    - "Before dinner the kids must get the mud off their fingers, so pick the goal with what they should scrub them with."
    - "Please locate what makes bubbles when you scrub your palms at the basin."
    - "Dad has been gardening and his nails are black, so find what gets the dirt off."
    - "Head over to the bar of soap."

- name: hairbrush
  label: hairbrush
  synonyms: [hair brush, comb]
  shape: compact
  need: untangling hair
  facts:
    - "It has rows of bristles on a handle."
    - "It smooths out tangles and knots."
  instructions:
    - "Lily's curls are full of knots; go to what will untangle them."
    - "Go to what Grandma runs through her grey locks every morning."
    - "Before the school photo, find what will tidy Max's messy fringe."
    - "Go and stand by the hairbrush."

- name: toothpaste
  label: toothpaste
  synonyms: [tooth gel, dental paste]
  shape: long
  need: brushing before bed
  facts:
    - "It is squeezed onto a brush."
    - "Its minty flavour freshens the breath."
  instructions:
    - "To get Kai's dry brush ready for bedtime, head to what gets squeezed onto it."
    - "Search out the minty stuff we squeeze out every morning and night."
    - "Grandpa wants to freshen his breath before the dentist, so head for what he scrubs his molars with."
    - "Scoot over to the toothpaste."

- name: toilet roll
  label: toilet roll
  synonyms: [toilet paper, loo roll]
  shape: round
  need: restocking the bathroom
  facts:
    - "It is wound around a cardboard core."
    - "It is kept next to the lavatory."
  instructions:
    - "Someone is stuck in the bathroom with an empty holder; go to a fresh supply."
    - "Find what always runs out at the worst moment in the lavatory."
    - "Before the guests arrive, restock the bathroom: head to what goes on the holder beside the WC."
    - "Go to the goal next to the toilet roll."

- name: sunscreen
  label: sunscreen
  synonyms: [sun cream, sunblock]
  shape: compact
  need: protecting skin from burning
  facts:
    - "It protects skin from sunburn."
    - "It should be reapplied after swimming."
  instructions:
    - "We're off to the beach and our skin will burn without protection; find what we need."
    - "Seek out the lotion that protects pale skin at the seaside."
    - "Before the picnic in the park, fetch what shields us from UV rays."
    - "I need the sunscreen; go to it."

- name: water bottle
  label: water bottle
  synonyms: [drinking bottle, flask]
  shape: long
  need: quenching someone's thirst
  facts:
    - "It can be refilled and carried around."
    - "It keeps a drink handy on walks."
  instructions:
    - "Leo is desperately thirsty after his run; the goal with something he can sip from is where you should go."
    - "Head for what Amy carries in her backpack so she stays hydrated."
    - "Grandpa is parched on the garden bench, so find something that will quench his thirst."
    - "Hurry over to the water bottle."

- name: fruit bowl
  label: fruit bowl
  synonyms: [bowl of fruit, fruit basket]
  shape: round
  need: a healthy snack
  facts:
    - "It holds apples, bananas and oranges."
    - "It usually sits on a kitchen table."
  instructions:
    - "The kids want a healthy snack; go to where the apples and bananas are."
    - "Go to what Sophie can pick a ripe pear from."
    - "Mum fancies a tangerine, so head to the dish where the oranges are piled."
    - "Go to the goal beside the fruit bowl."

# ---- household chores and fixes ----
- name: mop
  label: mop
  synonyms: [floor mop, wet mop]
  shape: long
  need: cleaning a liquid mess
  facts:
    - "It has a long handle and an absorbent head."
    - "It is wrung out and pushed across hard surfaces to wash them."
  instructions:
    - "Juice is splashed all over the kitchen tiles; go to what will swab them."
    - "The dog knocked over his drink and there is a puddle by the door: find the long-handled thing for that."
    - "Head for what you push across the tiles to wash away sticky spills."
    - "Go to the goal next to the mop."

- name: dustpan and brush
  label: dustpan and brush
  synonyms: [dustpan, hand brush]
  shape: compact
  need: sweeping up crumbs and shards
  facts:
    - "It sweeps small debris into a flat scoop."
    - "It is ideal for crumbs and broken glass."
  instructions:
    - "A glass shattered in the hallway and the shards must be swept up: go to the goal with what will do it."
    - "Toast crumbs are all under the table, so head for what scoops them up."
    - "Show me where the little sweeping set for tidying up bits and pieces is."
    - "Fetch the dustpan and brush."

- name: plunger
  label: plunger
  synonyms: [sink plunger, toilet plunger]
  shape: long
  need: clearing a blocked drain
  facts:
    - "It has a rubber cup on a wooden handle."
    - "Pumping it clears a blocked drain."
  instructions:
    - "With the loo clogged and the water rising, make your way to what clears the blockage."
    - "Head for the rubber suction cup on a stick."
    - "The bathroom basin won't drain; the thing you push up and down to free it is what you should go to."
    - "Your target is the goal with the plunger."

- name: toolbox
  label: toolbox
  synonyms: [tool kit, tool chest]
  shape: compact
  need: fixing something broken
  facts:
    - "It holds hammers, screwdrivers and spanners."
    - "It usually has a handle for carrying."
  instructions:
    - "The shelf is wobbly and needs its screws tightened; go to where the screwdrivers are kept."
    - "Head for the sturdy container with the hammer and the wrenches in it."
    - "The cupboard hinge is loose, so find what Dad would need to fix it."
    - "Go to the goal next to the toolbox."

- name: step ladder
  label: step ladder
  synonyms: [stepladder, ladder]
  shape: long
  need: reaching something high
  facts:
    - "It stands on its own with folding legs."
    - "It helps you reach high shelves."
  instructions:
    - "To reach the box of decorations on the top shelf, go to what we climb."
    - "Go to what Dad stands on to paint the ceiling."
    - "The smoke detector is beeping way up high, so head to the thing with rungs that opens out."
    - "Walk over to the step ladder, please."

- name: light bulb
  label: light bulb
  synonyms: [spare bulb, lamp bulb]
  shape: compact
  need: replacing a blown bulb
  facts:
    - "It glows when electricity flows through it."
    - "It screws into a socket."
  instructions:
    - "The hallway fitting has blown; go to a new one we can screw in."
    - "Go and get a fresh glass globe to screw into the dead socket in the hall."
    - "Head to what goes into the ceiling socket when the old one burns out."
    - "Find the light bulb."

- name: watering can
  label: watering can
  synonyms: [watering pot, sprinkling can]
  shape: compact
  need: giving thirsty plants a drink
  facts:
    - "It has a long spout for pouring."
    - "It carries water to plants."
  instructions:
    - "The ferns on the windowsill are drooping and dry, so seek out whatever will give them a drink."
    - "The tomato seedlings are parched, so head to the thing with the long spout."
    - "Wander over to what the gardener fills at the tap before going round the flowerbeds."
    - "Go and stand by the watering can."

- name: recycling bin
  label: recycling bin
  synonyms: [recycling box, blue bin]
  shape: compact
  need: sorting empty bottles and paper
  facts:
    - "It collects paper, glass and plastic for reuse."
    - "It is emptied on collection day."
  instructions:
    - "These empty jars and old newspapers need sorting; go to where they belong."
    - "Take the flattened cereal cartons to what the council collects them in."
    - "Go to where plastic bottles go so they can be turned into something new."
    - "Scoot over to the recycling bin."

- name: fly swatter
  label: fly swatter
  synonyms: [swatter, bug swatter]
  shape: long
  need: getting rid of a buzzing insect
  facts:
    - "It has a flat mesh head on a long handle."
    - "It is for hitting insects."
  instructions:
    - "To deal with the mosquito whining around the kitchen, go to what you smack insects with."
    - "Pop over to the flat mesh paddle for dealing with a pesky gnat."
    - "A big moth keeps bumping into the ceiling, so head for what will knock it down."
    - "Trot over to the fly swatter."

- name: lint roller
  label: lint roller
  synonyms: [fluff roller, sticky roller]
  shape: compact
  need: removing fluff from clothes
  facts:
    - "It has a sheet of adhesive tape on a handle."
    - "It lifts pet hair off clothes."
  instructions:
    - "Before the wedding, Dad's black suit must lose all that pet hair; pick the goal with what will lift it off."
    - "Could you go to the tacky sheet on a handle that picks bits off a jumper?"
    - "The velvet coat is speckled with dust, so head for what you dab it with to make it spotless."
    - "Make your way to the lint roller."

- name: shoe polish
  label: shoe polish
  synonyms: [boot polish, shoe cream]
  shape: compact
  need: making leather shine
  facts:
    - "It is a waxy cream rubbed into leather."
    - "It hides scuffs and brings up a shine."
  instructions:
    - "Make Dad's scuffed leather brogues gleam before the interview by going to what he needs."
    - "Look for the tin of black wax for buffing up school footwear."
    - "The army cadet must shine his parade footwear tonight, so head for what he needs."
    - "The shoe polish is what you want; go there."

- name: sewing kit
  label: sewing kit
  synonyms: [needle and thread, mending kit]
  shape: compact
  need: fixing torn clothes
  facts:
    - "It holds needles, thread and pins."
    - "It is used to mend torn clothes."
  instructions:
    - "A button came off Anna's coat; go to what lets her stitch it back on."
    - "There is a rip in Ben's trousers, so head for the little tin of pins and spools."
    - "Go to what you would use to darn a hole in a sock."
    - "Head over to the sewing kit."

- name: bike pump
  label: bike pump
  synonyms: [bicycle pump, tyre pump]
  shape: long
  need: putting air into a flat wheel
  facts:
    - "It pushes air into tyres and balls."
    - "It has a hose that fits onto a valve."
  instructions:
    - "Ben's wheel has gone soft, and your task is to reach what puts air back into it."
    - "The football is flat, so find what will inflate it again."
    - "Tom needs something before he can cycle to school on that saggy wheel; go to it."
    - "Find the bike pump."

- name: fire extinguisher
  label: fire extinguisher
  synonyms: [extinguisher, foam canister]
  shape: round
  need: putting out a small fire
  facts:
    - "It sprays foam or powder onto flames."
    - "It is usually painted red."
  instructions:
    - "A pan of oil is burning on the stove; go to what will smother the flames."
    - "Something is smouldering in the wastepaper basket, so head to the red cylinder that puts it out."
    - "Go to what you would spray on a blaze in the kitchen."
    - "Run to the fire extinguisher."

# ---- errands and everyday tasks ----
- name: mail
  label: mail
  synonyms: [post, letters]
  shape: compact
  need: collecting today's letters
  facts:
    - "It usually arrives in envelopes."
    - "Bills and postcards are part of it."
  instructions:
    - "Dad is expecting an envelope from the bank, so see what came through the door this morning."
    - "Go and find today's envelopes and parcels by the entrance."
    - "Grandma wants to know if her birthday cards have come, so check what the courier pushed under the door."
    - "Go to the mail."

- name: bunch of keys
  label: bunch of keys
  synonyms: [house keys, key ring]
  shape: compact
  need: unlocking the door
  facts:
    - "It hangs on a hook by the front door."
    - "It unlocks the front door and the shed."
  instructions:
    - "Mum is stuck on the doorstep and only one thing will open the front door: go to it."
    - "Dad is leaving for work and can't find what he locks up with; head there."
    - "Trot over to the jingling thing that unlocks the car and the front door."
    - "Find the bunch of keys."

- name: umbrella
  label: umbrella
  synonyms: [brolly, parasol]
  shape: long
  need: staying dry in the rain
  facts:
    - "It folds open into a canopy."
    - "It keeps rain off your head."
  instructions:
    - "Sam is about to leave in the pouring rain; hurry to what will stop him getting drenched."
    - "Head to the thing Nina should take so she won't get soaked walking to school."
    - "With showers forecast all afternoon, find what folds open over your head."
    - "Go to the goal next to the umbrella."

- name: rain boots
  label: rain boots
  synonyms: [wellies, gumboots]
  shape: compact
  need: walking through mud
  facts:
    - "They keep feet dry in puddles and mud."
    - "They are made of rubber."
  instructions:
    - "The allotment is pure mud and Jo's feet must stay dry out there; choose the goal with what she should wear."
    - "Hunt down the tall rubber footwear for splashing in puddles."
    - "Before the farm walk, the kids need something to pull on to stomp through the mud; go to it."
    - "Look for the rain boots and go to them."

- name: dog leash
  label: dog leash
  synonyms: [dog lead, lead]
  shape: long
  need: taking the dog for a walk
  facts:
    - "It clips onto a collar."
    - "It keeps a pet close on walks."
  instructions:
    - "Rex is whining by the door for his walk, so fetch what we clip onto his collar."
    - "Show me where the strap for taking the puppy round the park is."
    - "The spaniel needs to go out, so head to what keeps him close on the street."
    - "Find the dog leash."

- name: cat food
  label: cat food
  synonyms: [cat kibble, pet food]
  shape: compact
  need: feeding a hungry cat
  facts:
    - "It is dry kibble made for cats."
    - "It is kept sealed so it stays crunchy."
  instructions:
    - "The kitten is meowing at her empty dish; go to what will fill it."
    - "Go to what Whiskers eats for breakfast."
    - "Our tabby hasn't had dinner yet, so head to the dry biscuits for her."
    - "The cat food is what you want; go there."

- name: mobile phone
  label: mobile phone
  synonyms: [cell phone, smartphone]
  shape: compact
  need: calling someone
  facts:
    - "It makes calls and sends messages."
    - "It is usually kept in a pocket."
  instructions:
    - "Mum needs to ring the doctor; find her something to call from."
    - "Nip over to the thing Dad uses to text his friends."
    - "Aunt Rosa is waiting for a call back, so head to what Jamal can dial her on."
    - "Go over to the mobile phone."

- name: remote control
  label: remote control
  synonyms: [tv remote, clicker]
  shape: compact
  need: changing the channel
  facts:
    - "It has rows of small buttons."
    - "It often gets lost between sofa cushions."
  instructions:
    - "Dad wants to switch the telly over to the football, which means heading to what changes the channel."
    - "The volume is far too loud, so find the handset that turns the television down."
    - "Can you find what the family points at the screen to pick a film?"
    - "Go and stand by the remote control."

- name: alarm clock
  label: alarm clock
  synonyms: [clock, wake-up clock]
  shape: round
  need: getting up on time
  facts:
    - "It rings loudly at a set time."
    - "It usually sits on a nightstand."
  instructions:
    - "Tom's flight is at six tomorrow and he must get up in time, so go and stand by what will make sure of that."
    - "Go to what rings on the nightstand every morning."
    - "Head for what Sara sets before bed so she isn't late for school."
    - "Hurry to the alarm clock."

- name: notepad
  label: notepad
  synonyms: [writing pad, notebook]
  shape: compact
  need: jotting something down
  facts:
    - "It is a stack of blank pages bound together."
    - "It is handy for shopping lists."
  instructions:
    - "Dad needs to jot down a recipe from the radio; go to something he can scribble it on."
    - "Seek out the pages where Mum keeps her shopping list."
    - "Head for what you can sketch a quick message on for the neighbour."
    - "Walk over to the notepad."

- name: tape dispenser
  label: tape dispenser
  synonyms: [sticky tape, sellotape]
  shape: compact
  need: sealing or sticking paper
  facts:
    - "It holds a reel of clear adhesive strip."
    - "Its serrated edge tears off a neat piece."
  instructions:
    - "This torn page of the storybook needs mending; go to the clear adhesive strip on a reel."
    - "Go to what seals the flaps of the parcel shut."
    - "Emma wants to put up her poster without a nail, so head for what will stick it to the wall."
    - "I need the tape dispenser; go to it."

- name: calculator
  label: calculator
  synonyms: [adding machine, pocket calculator]
  shape: compact
  need: doing sums
  facts:
    - "It does arithmetic at the press of a button."
    - "It has a small display for numbers."
  instructions:
    - "Tim is stuck on a long division sum; go to what will work out the answer."
    - "I'd like you to go to the gadget with number buttons for totting up the bills."
    - "Mum wants to split the restaurant bill eight ways, so head to what does the maths."
    - "Your target is the goal with the calculator."

- name: dictionary
  label: dictionary
  synonyms: [lexicon, wordbook]
  shape: compact
  need: looking up a meaning or spelling
  facts:
    - "It lists words in alphabetical order."
    - "It gives each word's meaning and spelling."
  instructions:
    - "Zoe wants to know what ephemeral means; go to the thick volume that explains it."
    - "Settle the argument about how to spell a tricky term by going to what lists the spellings."
    - "Head for the heavy reference book with all the definitions listed alphabetically."
    - "Look for the dictionary and go to it."

- name: pencil sharpener
  label: pencil sharpener
  synonyms: [sharpener, crayon sharpener]
  shape: compact
  need: putting a point back on a pencil
  facts:
    - "It has a small blade that shaves wood away."
    - "It restores a fine point to a pencil."
  instructions:
    - "Sara's colouring sticks have all gone blunt; make your way to what will give them a point again."
    - "Look for the little gadget with a blade that shaves a blunt tip into a fine point."
    - "Before the drawing test, head for what Leo needs to fix his worn-down graphite stick."
    - "Make your way to the pencil sharpener."

- name: stapler
  label: stapler
  synonyms: [staple gun, paper stapler]
  shape: compact
  need: fastening pages together
  facts:
    - "It drives small metal clips through paper."
    - "It sits on most office desks."
  instructions:
    - "This ten-page report needs its pages fastened together, and you should go to what will do it."
    - "Wander over to what clips the homework sheets together with a tiny metal wire."
    - "Locate the desk gadget that pins a stack of pages with one press."
    - "Trot over to the stapler."

- name: kitchen scale
  label: kitchen scale
  synonyms: [weighing scale, food scale]
  shape: compact
  need: weighing ingredients
  facts:
    - "It shows how heavy something is."
    - "Bakers use it to measure flour and sugar."
  instructions:
    - "The cake recipe asks for exactly 200 grams of flour, so find what will measure it."
    - "Help Dad find out how many grams of pasta he is cooking by going to the gadget that tells him."
    - "Head for what says whether the parcel is over one kilo."
    - "The kitchen scale is what you want; go there."

- name: tape measure
  label: tape measure
  synonyms: [measuring tape, retractable rule]
  shape: compact
  need: measuring length
  facts:
    - "It pulls out into a long marked strip."
    - "It shows lengths in centimetres and inches."
  instructions:
    - "To check whether the sofa will fit through the door, go to what tells how long things are."
    - "Grandpa wants to check how wide the window is before buying curtains; take him to what he uses."
    - "Head for the little reel that pulls out to show centimetres."
    - "Go to the goal next to the tape measure."

- name: wrapping paper
  label: wrapping paper
  synonyms: [gift wrap, giftwrap]
  shape: long
  need: wrapping a present
  facts:
    - "It is decorated with bright patterns."
    - "It covers presents before they are given."
  instructions:
    - "Tomorrow is Ella's birthday and her present is still bare, so look for what will make it look pretty."
    - "Christmas is tomorrow and the presents still look plain; hurry to what will dress them up."
    - "Head for the colourful sheets for hiding a birthday surprise."
    - "Go to the wrapping paper."

- name: oven mitt
  label: oven mitt
  synonyms: [oven glove, pot holder]
  shape: compact
  need: handling hot trays
  facts:
    - "It is thick and padded against heat."
    - "It protects hands from hot trays."
  instructions:
    - "The roast is ready to come out and hands need protecting from the hot tray; go and find the thing for that."
    - "Pop over to the padded thing Mum wears to lift the sizzling casserole."
    - "The cookies are done and Sam must grab the scorching tray safely; seek what protects her fingers."
    - "Fetch the oven mitt."

- name: corkscrew
  label: corkscrew
  synonyms: [wine opener, bottle opener]
  shape: compact
  need: uncorking a bottle
  facts:
    - "It has a metal spiral that twists into a cork."
    - "It is used to uncork bottles."
  instructions:
    - "Guests arrived with a vintage red whose stopper must come out; seek what will pull it."
    - "Search out the twisting spiral for getting the cork out of the claret."
    - "Dad can't pour the merlot for dinner yet, so head for what he needs."
    - "Go over to the corkscrew, please."

- name: shopping bag
  label: shopping bag
  synonyms: [tote bag, carrier bag]
  shape: compact
  need: carrying groceries home
  facts:
    - "It is a sturdy reusable sack with handles."
    - "It saves buying plastic ones at the till."
  instructions:
    - "Mum is off to the market and needs something to carry the groceries home in; go to it."
    - "Could you go to what we take to the supermarket instead of buying plastic ones?"
    - "Head for the reusable sack for bringing the weekly groceries home."
    - "Go to the shopping bag."
