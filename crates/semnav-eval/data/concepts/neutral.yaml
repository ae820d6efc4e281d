# Neutral obstacles: ordinary, harmless things that neither help nor hurt any errand.
# Each entry: name (split key, unique across concept files), label, shape.

- name: cardboard box
  label: cardboard box
  shape: compact

- name: wooden crate
  label: wooden crate
  shape: compact

- name: shoe rack
  label: shoe rack
  shape: long

- name: plastic storage tub
  label: storage tub
  shape: compact

- name: rolled rug
  label: rolled rug
  shape: long

- name: wooden pallet
  label: wooden pallet
  shape: compact

- name: wooden plank
  label: wooden plank
  shape: long

- name: cardboard tube
  label: cardboard tube
  shape: long

- name: doorstop
  label: doorstop
  shape: compact

- name: plastic crate
  label: plastic crate
  shape: compact

- name: side table
  label: side table
  shape: round

- name: ottoman
  label: ottoman
  shape: compact

- name: hula hoop
  label: hula hoop
  shape: round

- name: dumbbell
  label: dumbbell
  shape: long

- name: tennis racket
  label: tennis racket
  shape: long

- name: guitar case
  label: guitar case
  shape: long

- name: teddy bear
  label: teddy bear
  shape: compact

- name: toy drum
  label: toy drum
  shape: round

- name: wooden barrel
  label: wooden barrel
  shape: round

- name: hatbox
  label: hatbox
  shape: round

- name: curtain rod
  label: curtain rod
  shape: long

- name: filing cabinet
  label: filing cabinet
  shape: compact

- name: garden gnome
  label: garden gnome
  shape: compact

- name: floor pouf
  label: pouf
  shape: round

- name: magazine rack
  label: magazine rack
  shape: compact

- name: folding screen
  label: folding screen
  shape: long

- name: sledge
  label: sledge
  shape: long

- name: bean bag
  label: bean bag
  shape: round
