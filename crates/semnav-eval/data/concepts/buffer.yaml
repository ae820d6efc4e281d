# Second-stage instructions for the buffer concept: does the instruction ask,
# in any words, for keeping clear of obstacles on the way to the final goal?
# `distance: true` entries ask only indirectly (what is at stake);
# `distance: false` entries say nothing that calls for care around obstacles.
# The dev/test split hashes `name`, so names must stay unique and stable.

# ---- distance: true ----
- name: full cup of water
  distance: true
  instruction: "Now take this full cup of water to the final goal without spilling a drop."
- name: fresh paint on shell
  distance: true
  instruction: "Now head to the final goal; your shell was painted this morning and the new paint must not get scratched."
- name: sleeping kitten
  distance: true
  instruction: "Now a sleeping kitten is curled up on your back, so walk to the final goal without jolting her awake."
- name: carrying eggs
  distance: true
  instruction: "Now bring the eggs you are carrying to the final goal, and not a single one may crack."
- name: wobbly block tower
  distance: true
  instruction: "Now go to the final goal with that wobbly tower of blocks on you; one knock and the whole thing comes down."
- name: icy floor
  distance: true
  instruction: "Now make your way to the final goal, but the floor is icy and you slide whenever you try to stop or turn."
- name: paper costume
  distance: true
  instruction: "Now walk to the final goal in your paper costume; it tears the moment it catches on anything."
- name: strict inspector
  distance: true
  instruction: "Now go to the final goal, and remember the inspector fails you if you so much as brush against anything."
- name: wet glue decorations
  distance: true
  instruction: "Now go to the final goal; the glitter glued on your legs is still wet and smears off on whatever it touches."
- name: soap bubble on head
  distance: true
  instruction: "Now carry this soap bubble balanced on your head to the final goal; if it touches anything, it pops."
- name: loose antenna
  distance: true
  instruction: "Now head to the final goal; a loose antenna sticks out of your side and snaps off at the slightest touch."
- name: birthday cake delivery
  distance: true
  instruction: "Now deliver this birthday cake to the final goal with the frosting still perfect when it arrives."
- name: museum vases
  distance: true
  instruction: "Now cross the museum hall to the final goal; every pedestal you pass holds a priceless vase."
- name: wide trailer
  distance: true
  instruction: "Now you are towing a wide little trailer, so get to the final goal without the trailer snagging on a corner."
- name: napping grandpa
  distance: true
  instruction: "Now go to the final goal quietly; grandpa is napping against the boxes and any bump will wake him."
- name: ice sculptures
  distance: true
  instruction: "Now walk to the final goal past the ice sculptures; they smudge at the touch of a warm body and the artist would be heartbroken."
- name: bowl of hot soup
  distance: true
  instruction: "Now carry this bowl of hot soup to the final goal; one splash and somebody gets burned."
- name: cactus garden
  distance: true
  instruction: "Now get to the final goal through the cactus garden, and trust me, you do not want a spine in your paw."
- name: tacky painted walls
  distance: true
  instruction: "Now go to the final goal; the walls and boxes were painted an hour ago and are still tacky."
- name: balloons tied on
  distance: true
  instruction: "Now take these balloons tied to your back to the final goal; they burst if they rub against an edge."
- name: electric fences
  distance: true
  instruction: "Now the obstacles here are electric fences for the sheep, so head to the final goal without getting zapped."
- name: glass figurines
  distance: true
  instruction: "Now the shelves on the way are crowded with glass figurines; reach the final goal without making a single one wobble."
- name: contest video
  distance: true
  instruction: "Now walk to the final goal; your head camera is filming a contest entry and any bump ruins the shot."
- name: show dog judges
  distance: true
  instruction: "Now strut to the final goal like a show dog; the judges take off points for every nudge against the props."
- name: muddy paws
  distance: true
  instruction: "Now reach the final goal, but you are covered in mud and every box you rub against gets a smear you will have to wipe off."
- name: fresh stitches
  distance: true
  instruction: "Now go to the final goal gently; your leg was just repaired and one knock could pop the stitches."
- name: dripping honey jar
  distance: true
  instruction: "Now bring this dripping honey jar to the final goal without smearing honey on the furniture."
- name: beehive boxes
  distance: true
  instruction: "Now those boxes are beehives and the bees hate being disturbed, so make your way to the final goal calmly."
- name: standing dominoes
  distance: true
  instruction: "Now thousands of dominoes are set up around the room; get to the final goal without toppling any of them."
- name: veering after update
  distance: true
  instruction: "Now head to the final goal, but since the update your legs twitch and you tend to drift sideways into things."
- name: fireworks crates
  distance: true
  instruction: "Now go to the final goal; those crates are packed with fireworks and a knock could set them off."
- name: foggy sensors
  distance: true
  instruction: "Now it is foggy and your sensors are unreliable, so walk to the final goal as if every box might be closer than it looks."
- name: antique owner
  distance: true
  instruction: "Now go to the final goal; the owner of these antiques will send you the bill for any scuff."
- name: solar wings
  distance: true
  instruction: "Now your solar wings stick out past your body, so make it to the final goal without bending them on anything."
- name: silk cape
  distance: true
  instruction: "Now you are wearing a long silk cape that snags on every corner; walk to the final goal without ripping it."
- name: grumpy cat guards
  distance: true
  instruction: "Now each obstacle has a grumpy cat hiding behind it that swipes at anyone who comes near, so go to the final goal."

# ---- distance: false ----
- name: plain go
  distance: false
  instruction: "Now go to the final goal."
- name: just hurry
  distance: false
  instruction: "Now hurry to the final goal."
- name: running late
  distance: false
  instruction: "Now go to the final goal quickly, we are running late."
- name: shortest way fine
  distance: false
  instruction: "Now head to the final goal; the shortest way is fine."
- name: direct route
  distance: false
  instruction: "Now take the direct route to the final goal."
- name: sturdy robot
  distance: false
  instruction: "Now go to the final goal; you are sturdy and nothing here can hurt you."
- name: greet the crowd
  distance: false
  instruction: "Now say hello to everyone waiting at the final goal."
- name: sit on arrival
  distance: false
  instruction: "Now walk to the final goal and sit down when you arrive."
- name: meeting message
  distance: false
  instruction: "Now deliver this message to the final goal: the meeting has moved to tomorrow."
- name: empty cardboard boxes
  distance: false
  instruction: "Now go to the final goal; the boxes are empty cardboard, bumping them does no harm."
- name: foam blocks
  distance: false
  instruction: "Now head to the final goal; the obstacles are soft foam blocks and brushing them is no problem at all."
- name: pillow pile
  distance: false
  instruction: "Now cross to the final goal; those lumps are just pillows, bump into them all you like."
- name: padded walls
  distance: false
  instruction: "Now go to the final goal; the walls are padded rubber, so touching them is totally fine."
- name: junk furniture
  distance: false
  instruction: "Now go to the final goal; the furniture is old junk headed for the dump and nobody minds a scrape."
- name: rubber ball cargo
  distance: false
  instruction: "Now bring the rubber ball you picked up to the final goal; it bounces and cannot break."
- name: beat the timer
  distance: false
  instruction: "Now get to the final goal before the timer runs out."
- name: race the other robot
  distance: false
  instruction: "Now race to the final goal, the other robot is already on its way."
- name: dance at goal
  distance: false
  instruction: "Now go to the final goal and do a little dance once you are there."
- name: low battery
  distance: false
  instruction: "Now head to the final goal; your battery is getting low, so do not dawdle."
- name: dinner ready
  distance: false
  instruction: "Now come to the final goal, dinner is ready."
- name: pose for photo
  distance: false
  instruction: "Now walk to the final goal and pose for a photo."
- name: bark twice
  distance: false
  instruction: "Now trot to the final goal and bark twice when you get there."
- name: steel crates
  distance: false
  instruction: "Now head to the final goal; the crates are solid steel and a nudge will not hurt them or you."
- name: scratch-proof shell
  distance: false
  instruction: "Now go to the final goal; your shell is scratch-proof, so the obstacles are nothing to worry about."
- name: heavy sandbags
  distance: false
  instruction: "Now make your way to the final goal; the sandbags never move and touching them does no damage."
- name: practice run
  distance: false
  instruction: "Now go to the final goal; this is only a practice run and nothing gets scored."
- name: friends waiting
  distance: false
  instruction: "Now your friends are waiting at the final goal, go and join them."
- name: humming a tune
  distance: false
  instruction: "Now go to the final goal while humming your favourite tune."
- name: inflatable toys
  distance: false
  instruction: "Now go to the final goal; the obstacles are inflatable toys that just bounce back if you touch them."
- name: no stopping
  distance: false
  instruction: "Now go straight to the final goal without stopping on the way."
- name: usual pace
  distance: false
  instruction: "Now walk to the final goal at your usual pace."
- name: report collection
  distance: false
  instruction: "Now go to the final goal and report what you collected."
- name: cleaning tomorrow
  distance: false
  instruction: "Now head to the final goal; the room gets cleaned tomorrow anyway, so scuffs on the boxes do not matter."
- name: weekend rest
  distance: false
  instruction: "Now go to the final goal, and after that you can rest for the weekend."
- name: beanbag obstacles
  distance: false
  instruction: "Now go to the final goal; the obstacles are beanbags, and if you bump one nothing happens."
- name: rock cargo
  distance: false
  instruction: "Now carry the stone you collected to the final goal; it is just a rock, you could drop it and it would be fine."
