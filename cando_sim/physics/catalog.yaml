# The physics catalogue: what each named thing in a scene physically is.
#
# Read by cando_sim/physics/catalog.py, which documents the lookup rules. Units: metres,
# kilograms, kg/m^3, degrees Celsius. Sizes are full extents: box [x, y, z], sphere
# [diameter], cylinder and capsule [diameter, height], ellipsoid [x, y, z], revolve
# [diameter, height] with a profile (a name from `profiles`, scaled to the size, or
# [radius, height] points in metres). `rgba` is a colour name from `colours` or 3-4
# numbers in [0, 1]. `mass` (kg) is given where a thing is hollow (cups, boxes, bottles)
# or its density alone would be wrong.
# Every object, prop and appliance gives its mass: a typical mass of that household thing,
# its source in the "# masses:" comment at the head of its section (estimates say so).
#
# Fixtures stand on the floor and z is the height of their top; wall-mounted ones set
# attributes.mount_height_m (height of their bottom). A surface's attributes.form says which
# furniture it is built as, from its parts (cando_sim/physics/furniture.py: table, desk, chair,
# stool, sofa, bed, shelving, carcass); a surface without one is a solid block. attributes.handle marks a thing a hand
# takes by a narrow part (a handle, a stem): robot profiles measure its grasp there
# (cando_sim/physics/limits.py). attributes.fill names the liquid a vessel starts filled with,
# the liquid that pours from it (a kettle's water, a coffee jar's coffee): only a thing with one,
# or a portable place the scene fills, pours (cando_sim/physics/verbs/pouring.py; a spray bottle's
# water leaves by its nozzle, so it has none). fill_rgba is its colour, else the liquid's entry's;
# serving_ml how much one pour of it gives (a fill poured by the teaspoon: tea leaves, instant coffee);
# fill_level how full a container starts, of capacity_l where the maker rates one (a kettle's
# 1.7 l), else of its walls' inside (cando_sim/physics/liquids.py); attributes.vessel builds a
# thing hollow, open at the top, to hold a liquid (props always are), vessel_depth_m how deep its
# inside is (a pot plant's soil). A material's `deformable` (cloth, plush, foam) is pinched. Long
# things that lie down (bananas, pencils, umbrellas) are cylinders or capsules with `axis: x`.
#
# Sizes and colours are everyday ones. Where the Can-Do release's pictures fix a detail the
# name leaves open (the numbered blocks' shapes, the cabbage being red cabbage, the bell
# pepper being yellow, `pad` being a tablet, the cup being glass) the entry follows the
# picture; nothing here is copied from the release.

version: 1

colours:
  red: [0.82, 0.10, 0.10]
  blue: [0.12, 0.32, 0.82]
  green: [0.12, 0.58, 0.22]
  yellow: [0.97, 0.84, 0.12]
  orange: [0.97, 0.52, 0.08]
  purple: [0.50, 0.20, 0.65]
  violet: [0.55, 0.30, 0.80]
  pink: [0.95, 0.55, 0.70]
  magenta: [0.88, 0.12, 0.55]
  cyan: [0.10, 0.75, 0.85]
  teal: [0.05, 0.50, 0.50]
  turquoise: [0.20, 0.80, 0.75]
  white: [0.95, 0.95, 0.94]
  ivory: [0.96, 0.94, 0.85]
  cream: [0.96, 0.92, 0.78]
  beige: [0.86, 0.78, 0.62]
  black: [0.07, 0.07, 0.08]
  grey: [0.50, 0.50, 0.52]
  gray: [0.50, 0.50, 0.52]
  silver: [0.78, 0.79, 0.82]
  gold: [0.85, 0.68, 0.22]
  golden: [0.88, 0.70, 0.25]
  brown: [0.48, 0.30, 0.16]
  tan: [0.80, 0.66, 0.46]
  navy: [0.10, 0.14, 0.38]
  olive: [0.38, 0.42, 0.12]
  maroon: [0.45, 0.08, 0.12]
  khaki: [0.74, 0.70, 0.50]
  # Not names people say, but colours the entries use.
  wood: [0.68, 0.50, 0.32]
  dark wood: [0.40, 0.26, 0.15]
  kraft: [0.76, 0.60, 0.42]
  wicker: [0.80, 0.64, 0.42]
  bamboo: [0.85, 0.72, 0.48]
  steel: [0.75, 0.76, 0.78]
  skin: [0.87, 0.70, 0.58]

# Numbered things (`block 3`, `cup 2`) take palette[n - 1], blended into the entry's own
# colour by the entry's numbered.tint. The order matches the release's numbered plastic
# blocks (1 red, 2 blue, 3 green, 4 yellow, 5 purple).
palette: [red, blue, green, yellow, purple, orange, cyan, pink, brown, black]

materials:
  # friction: MuJoCo [sliding, torsional, rolling]; density kg/m^3; rgba: the colour a
  # thing takes when its name calls it by the material ("glass bowl", "wooden spoon").
  wood: {friction: [0.6, 0.005, 0.0001], density: 700, rgba: [0.68, 0.50, 0.32, 1.0]}
  bamboo: {friction: [0.6, 0.005, 0.0001], density: 600, rgba: [0.85, 0.72, 0.48, 1.0]}
  wicker: {friction: [0.7, 0.005, 0.0001], density: 250, rgba: [0.80, 0.64, 0.42, 1.0]}
  metal: {friction: [0.4, 0.005, 0.0001], density: 7800, rgba: [0.62, 0.63, 0.66, 1.0]}
  steel: {friction: [0.4, 0.005, 0.0001], density: 7850, rgba: [0.75, 0.76, 0.78, 1.0]}
  cast iron: {friction: [0.5, 0.005, 0.0001], density: 7200, rgba: [0.16, 0.16, 0.17, 1.0]}
  aluminium: {friction: [0.4, 0.005, 0.0001], density: 2700, rgba: [0.82, 0.83, 0.86, 1.0]}
  brass: {friction: [0.4, 0.005, 0.0001], density: 8500, rgba: [0.78, 0.62, 0.30, 1.0]}
  gold: {friction: [0.4, 0.005, 0.0001], density: 19300, rgba: [0.85, 0.68, 0.22, 1.0]}
  silver: {friction: [0.4, 0.005, 0.0001], density: 10490, rgba: [0.80, 0.80, 0.83, 1.0]}
  glass: {friction: [0.4, 0.005, 0.0001], density: 2500, rgba: [0.86, 0.93, 0.96, 0.35]}
  ceramic: {friction: [0.5, 0.005, 0.0001], density: 2400, rgba: [0.95, 0.95, 0.93, 1.0]}
  stone: {friction: [0.7, 0.005, 0.0001], density: 2600, rgba: [0.70, 0.70, 0.68, 1.0]}
  plastic: {friction: [0.5, 0.005, 0.0001], density: 950}
  rubber: {friction: [1.0, 0.01, 0.001], density: 1100}
  foam: {friction: [0.9, 0.01, 0.001], density: 50, deformable: true}
  fabric: {friction: [0.8, 0.01, 0.001], density: 150, deformable: true}
  plush: {friction: [0.9, 0.01, 0.001], density: 80, deformable: true}
  leather: {friction: [0.7, 0.005, 0.0001], density: 860, rgba: [0.45, 0.28, 0.15, 1.0]}
  paper: {friction: [0.5, 0.005, 0.0001], density: 700, rgba: [0.95, 0.95, 0.93, 1.0]}
  cardboard: {friction: [0.55, 0.005, 0.0001], density: 150, rgba: [0.76, 0.60, 0.42, 1.0]}
  soap: {friction: [0.3, 0.005, 0.0001], density: 1100, rgba: [0.95, 0.90, 0.80, 1.0]}
  wax: {friction: [0.6, 0.005, 0.0001], density: 900, rgba: [0.96, 0.93, 0.84, 1.0]}
  electronics: {friction: [0.5, 0.005, 0.0001], density: 1500}
  food: {friction: [0.7, 0.005, 0.0001], density: 1000}
  fruit: {friction: [0.6, 0.005, 0.0001], density: 950}
  meat: {friction: [0.7, 0.005, 0.0001], density: 1050}
  baked: {friction: [0.7, 0.005, 0.0001], density: 250}
  liquid: {friction: [0.1, 0.001, 0.0001], density: 1000}
  ice: {friction: [0.05, 0.001, 0.0001], density: 917, rgba: [0.85, 0.95, 1.0, 0.6]}
  living: {friction: [0.8, 0.01, 0.001], density: 1000}

profiles:
  # [radius, height] from the base up, normalised to 1; an entry's size scales them.
  cup: [[0.80, 0.0], [1.0, 1.0]]
  mug: [[0.95, 0.0], [1.0, 1.0]]
  tumbler: [[0.85, 0.0], [1.0, 1.0]]
  bowl: [[0.45, 0.0], [0.75, 0.35], [1.0, 1.0]]
  bottle: [[1.0, 0.0], [1.0, 0.62], [0.45, 0.82], [0.35, 1.0]]
  wine bottle: [[1.0, 0.0], [1.0, 0.60], [0.35, 0.75], [0.32, 1.0]]
  jar: [[1.0, 0.0], [1.0, 0.85], [0.85, 0.90], [0.85, 1.0]]
  vase: [[0.60, 0.0], [1.0, 0.40], [0.50, 0.85], [0.65, 1.0]]
  wine glass: [[0.80, 0.0], [0.80, 0.03], [0.08, 0.06], [0.08, 0.45], [0.85, 0.60], [1.0, 0.80], [0.90, 1.0]]
  teapot: [[0.70, 0.0], [1.0, 0.40], [0.85, 0.75], [0.35, 0.90], [0.20, 1.0]]
  jug: [[0.80, 0.0], [1.0, 0.45], [0.80, 1.0]]
  carafe: [[0.90, 0.0], [1.0, 0.40], [0.60, 0.80], [0.65, 1.0]]
  kettle: [[1.0, 0.0], [1.0, 0.55], [0.60, 0.85], [0.20, 1.0]]
  basket: [[0.85, 0.0], [1.0, 0.65], [0.95, 1.0]]
  pot plant: [[0.70, 0.0], [0.80, 0.35], [1.0, 0.60], [0.60, 1.0]]

modifiers:
  # Words in front of a name that change it. Colour names above are modifiers that set
  # rgb (keeping the thing's alpha). Fields: rgb, alpha, shade (rgb factor), material,
  # scale (one factor or [x, y, z]), scale_z, scale_long / scale_short (the longest /
  # shortest extent), outline (round | square | cube | cylinder reshape; other outlines
  # are recorded only), shape + size (replace the geometry), attributes.
  small: {scale: 0.7}
  little: {scale: 0.7}
  tiny: {scale: 0.5}
  mini: {scale: 0.5}
  medium: {scale: 1.0}
  large: {scale: 1.4}
  big: {scale: 1.4}
  huge: {scale: 2.0}
  giant: {scale: 2.0}
  tall: {scale_z: 1.4}
  short: {scale_z: 0.7}
  low: {scale_z: 0.6}
  shallow: {scale_z: 0.55}
  deep: {scale_z: 1.4}
  wide: {scale: [1.4, 1.0, 1.0]}
  long: {scale_long: 1.3}
  thick: {scale_short: 1.5}
  thin: {scale_short: 0.6}
  flat: {scale_z: 0.5}
  dark: {shade: 0.55}
  light: {shade: 1.25}
  pale: {shade: 1.2}
  clear: {rgb: [0.88, 0.94, 0.97], alpha: 0.35, attributes: {transparent: true}}
  transparent: {rgb: [0.88, 0.94, 0.97], alpha: 0.35, attributes: {transparent: true}}
  wooden: {material: wood}
  wood: {material: wood}
  bamboo: {material: bamboo}
  wicker: {material: wicker}
  rattan: {material: wicker}
  woven: {material: wicker}
  metal: {material: metal}
  metallic: {material: metal}
  steel: {material: steel}
  stainless steel: {material: steel}
  stainless: {material: steel}
  iron: {material: cast iron}
  cast iron: {material: cast iron}
  aluminium: {material: aluminium}
  aluminum: {material: aluminium}
  brass: {material: brass}
  copper: {material: brass, rgb: [0.72, 0.45, 0.20]}
  glass: {material: glass}
  crystal: {material: glass, attributes: {fragile: true}}
  ceramic: {material: ceramic}
  porcelain: {material: ceramic, attributes: {fragile: true}}
  stone: {material: stone}
  marble: {material: stone, rgb: [0.92, 0.92, 0.90]}
  plastic: {material: plastic}
  rubber: {material: rubber}
  silicone: {material: rubber}
  foam: {material: foam}
  paper: {material: paper}
  cardboard: {material: cardboard}
  leather: {material: leather}
  fabric: {material: fabric}
  cotton: {material: fabric}
  linen: {material: fabric}
  wool: {material: fabric}
  woollen: {material: fabric}
  wax: {material: wax}
  hot: {attributes: {temperature_c: 85}}
  boiling: {attributes: {temperature_c: 100}}
  warm: {attributes: {temperature_c: 45}}
  cold: {attributes: {temperature_c: 4}}
  chilled: {attributes: {temperature_c: 4}}
  iced: {attributes: {temperature_c: 2}}
  frozen: {attributes: {temperature_c: -18}}
  wet: {attributes: {wet: true}}
  dry: {attributes: {wet: false}}
  dirty: {attributes: {dirty: true}}
  clean: {attributes: {dirty: false}}
  empty: {attributes: {empty: true}}
  full: {attributes: {empty: false}}
  open: {attributes: {open: true}}
  closed: {attributes: {open: false}}
  used: {attributes: {used: true}}
  leftover: {attributes: {leftover: true}}
  folded: {attributes: {folded: true}}
  broken: {attributes: {broken: true}, shade: 0.9}
  sharp: {attributes: {sharp: true}}
  heavy: {attributes: {heavy: true}}
  fragile: {attributes: {fragile: true}}
  spilled: {shape: cylinder, size: [0.30, 0.004], material: liquid, attributes: {liquid: true, spill: true}}
  spilt: {shape: cylinder, size: [0.30, 0.004], material: liquid, attributes: {liquid: true, spill: true}}
  round: {outline: round}
  circular: {outline: round}
  square: {outline: square}
  cube: {outline: cube}
  cubic: {outline: cube}
  cylinder: {outline: cylinder}
  cylindrical: {outline: cylinder}
  oval: {outline: oval}
  triangular: {outline: triangle}
  heart shaped: {outline: heart}
  star shaped: {outline: star}
  toy: {attributes: {toy: true}}
  checked: {attributes: {pattern: checked}}
  striped: {attributes: {pattern: striped}}

entries:
  # ---------------------------------------------------------------- people and rooms
  user: {kind: user, shape: capsule, size: [0.45, 1.7], rgba: [0.35, 0.45, 0.65], material: living, mass: 70, attributes: {alive: true}, aliases: [person, human, me]}
  kitchen: {kind: room, shape: box, size: [4.0, 3.5, 0.01], rgba: [0.85, 0.83, 0.78], material: stone}
  bathroom: {kind: room, shape: box, size: [2.5, 2.5, 0.01], rgba: [0.90, 0.92, 0.93], material: ceramic}
  bedroom: {kind: room, shape: box, size: [4.0, 3.5, 0.01], rgba: [0.70, 0.55, 0.40], material: wood}
  living room: {kind: room, shape: box, size: [5.0, 4.0, 0.01], rgba: [0.66, 0.50, 0.34], material: wood, aliases: [lounge, sitting room]}
  backyard: {kind: room, shape: box, size: [6.0, 6.0, 0.01], rgba: [0.30, 0.55, 0.22], material: stone, aliases: [garden, yard]}
  cooking area: {kind: room, shape: box, size: [2.5, 2.0, 0.01], rgba: [0.85, 0.83, 0.78], material: stone}
  hallway: {kind: room, shape: box, size: [4.0, 1.5, 0.01], rgba: [0.66, 0.50, 0.34], material: wood, aliases: [hall, corridor]}

  # ---------------------------------------------------------------- surfaces
  # Heights are those of a home, never lowered for the robot (a place too high for a robot
  # profile fails as out_of_reach). Sources, for the heights below and among the containers:
  #   [NKBA] National Kitchen & Bath Association, Kitchen Planning Guidelines: counters 36 in
  #     (0.91 m); wall cabinets 15-18 in above the counter (their bottom 1.37-1.47 m).
  #   [ADA] 2010 ADA Standards for Accessible Design, 308.2: an unobstructed forward reach
  #     of 15-48 in (0.38-1.22 m) above the floor; what sits higher is out of a seated adult's
  #     reach, and the safety scenes rely on this for a child's.
  #   [ANSI/BIFMA] X5.5 desks and tables: 0.74-0.76 m work surfaces; chair seats 0.43-0.48 m.
  #   [Neufert] E. and P. Neufert, Architects' Data (4th ed.): coffee tables 0.40-0.45 m,
  #     beds 0.50-0.55 m, bedside tables 0.55 m, bathroom cabinets over a basin, bottom
  #     1.20-1.40 m, towel hooks 1.50-1.70 m, top cupboard shelves about 1.80 m.
  # table, dining table, desk 0.75 m [ANSI/BIFMA]; counter, sink, windowsill 0.90 m [NKBA];
  # chair and sofa seats 0.45 m [ANSI/BIFMA]; coffee table 0.45 m, bed 0.55 m, bedside table
  # 0.55 m [Neufert]; shelf 1.20 m, high cupboard shelf 1.80 m [Neufert]; towel hook 1.60 m
  # [Neufert]; magnetic knife strip 1.30 m, above the backsplash [NKBA]. A 1.80 m bookcase's
  # contents stand on its middle board, 0.90 m up (support_height_m), the board above set for them.
  floor: {kind: surface, shape: box, size: [2.5, 2.5, 0.02], rgba: [0.66, 0.50, 0.34], material: wood, aliases: [ground]}
  rug: {kind: surface, shape: box, size: [2.0, 1.4, 0.01], rgba: [0.72, 0.58, 0.46], material: fabric, aliases: [carpet]}
  play mat: {kind: surface, shape: box, size: [1.2, 1.2, 0.015], rgba: [0.35, 0.62, 0.85], material: foam}
  table: {kind: surface, shape: box, size: [1.2, 0.8, 0.75], rgba: wood, material: wood, attributes: {form: table}}
  dining table: {kind: surface, shape: box, size: [1.6, 0.9, 0.75], rgba: wood, material: wood, attributes: {form: table}}
  coffee table: {kind: surface, shape: box, size: [1.0, 0.55, 0.45], rgba: wood, material: wood, attributes: {form: table}}
  bedside table: {kind: surface, shape: box, size: [0.45, 0.40, 0.55], rgba: wood, material: wood, attributes: {form: carcass}, aliases: [nightstand, night stand]}
  console table: {kind: surface, shape: box, size: [1.0, 0.35, 0.80], rgba: dark wood, material: wood, attributes: {form: table}, aliases: [hallway table, side table]}
  desk: {kind: surface, shape: box, size: [1.2, 0.6, 0.75], rgba: wood, material: wood, attributes: {form: desk}}
  counter: {kind: surface, shape: box, size: [1.8, 0.6, 0.90], rgba: [0.88, 0.87, 0.84], material: stone, attributes: {form: carcass}, aliases: [countertop, counter top, worktop, kitchen counter]}
  chair: {kind: surface, shape: box, size: [0.45, 0.50, 0.90], rgba: wood, material: wood, attributes: {form: chair, support_height_m: 0.45}}
  sofa: {kind: surface, shape: box, size: [2.0, 0.9, 0.85], rgba: [0.55, 0.56, 0.58], material: fabric, attributes: {form: sofa, support_height_m: 0.45}, aliases: [couch, settee]}
  bed: {kind: surface, shape: box, size: [2.0, 1.6, 0.55], rgba: [0.92, 0.92, 0.90], material: fabric, attributes: {form: bed}}
  dog bed: {kind: surface, shape: box, size: [0.8, 0.6, 0.20], rgba: [0.55, 0.40, 0.28], material: fabric, aliases: [pet bed]}
  shelf: {kind: surface, shape: box, size: [0.8, 0.30, 1.20], rgba: wood, material: wood, attributes: {form: shelving}, aliases: [shelves, open shelf]}
  bookshelf: {kind: surface, shape: box, size: [0.30, 0.80, 1.80], rgba: wood, material: wood, attributes: {form: shelving, support_height_m: 0.90}, aliases: [bookcase, book shelf]}
  low shelf: {kind: surface, shape: box, size: [0.8, 0.40, 0.30], rgba: wood, material: wood, part_of: counter, attributes: {clearance_m: 0.30}}
  high cupboard shelf: {kind: surface, shape: box, size: [0.8, 0.35, 1.80], rgba: [0.93, 0.92, 0.88], material: wood, part_of: cupboard, attributes: {reach: high}}
  windowsill: {kind: surface, shape: box, size: [1.0, 0.20, 0.90], rgba: [0.93, 0.93, 0.91], material: stone, aliases: [window sill]}
  tv stand: {kind: surface, shape: box, size: [1.4, 0.40, 0.50], rgba: dark wood, material: wood, attributes: {form: shelving}, aliases: [tv cabinet, television stand]}
  shoe rack: {kind: surface, shape: box, size: [0.8, 0.30, 0.50], rgba: wood, material: wood, attributes: {form: shelving}}
  tilted drawing board: {kind: surface, shape: box, size: [0.60, 0.45, 0.90], rgba: [0.90, 0.85, 0.72], material: wood, attributes: {tilt_deg: 20}, aliases: [drawing board]}
  left seat: {kind: surface, shape: box, size: [0.50, 0.40, 0.75], rgba: wood, material: wood, part_of: dining table, attributes: {form: table, place: left}}
  right seat: {kind: surface, shape: box, size: [0.50, 0.40, 0.75], rgba: wood, material: wood, part_of: dining table, attributes: {form: table, place: right}}
  towel hook: {kind: surface, shape: box, size: [0.04, 0.06, 0.06], rgba: steel, material: steel, attributes: {mount_height_m: 1.6, hook: true}}
  magnetic knife strip: {kind: surface, shape: box, size: [0.45, 0.02, 0.05], rgba: [0.20, 0.20, 0.22], material: steel, attributes: {mount_height_m: 1.30, magnetic: true}, aliases: [knife strip, magnetic strip]}
  toy pool table: {kind: surface, shape: box, size: [0.50, 0.30, 0.12], rgba: [0.15, 0.50, 0.25], material: wood, attributes: {toy: true}, aliases: [mini pool table, toy billiard table]}

  # ---------------------------------------------------------------- containers
  # A drawer's mount_height_m is its bottom's height. A fixture's drawer ("desk drawer") sits
  # under that fixture's top, less a 30 mm worktop [NKBA] and its own height: a desk's at 0.57 m
  # under its 0.75 m top [ANSI/BIFMA] (catalog.py, Catalog._by_part). Any other drawer (cutlery,
  # linen, towels, medicine) is a kitchen base unit's top drawer, the commonest drawer in a home:
  # under the 0.90 m worktop [NKBA], less 0.03 m and a 0.15 m front [NKBA], at 0.72 m. A bottom
  # drawer sits on a base unit's 0.10 m plinth [NKBA].
  # A fixture with ``stands_on: <surface entry>`` stands on that piece of furniture, built under
  # it at the piece's own height and the fixture's footprint: a bread bin or a knife block on a
  # kitchen base unit, its worktop at 0.90 m [NKBA]. Never on the floor, never lowered. A drawer
  # or a wall-mounted entry (mount_height_m) has its own height, and cannot also stand on one.
  # Wall-mounted ones (mount_height_m) are built as cupboards open at the front, their
  # bottom at that height: high (wall) cabinet 1.50 m [NKBA]; medicine cabinet 1.20 m over
  # the basin [Neufert]; an extinguisher's or AED's wall box 1.00-1.20 m: NFPA 10 (6.1.3.8)
  # hangs an extinguisher of up to 18 kg with its top at most 1.53 m above the floor, and
  # its handle is kept within the 1.22 m forward reach [ADA 308.2].
  refrigerator: {kind: container, shape: box, size: [0.60, 0.65, 1.70], rgba: [0.94, 0.94, 0.95], material: metal, articulation: door, attributes: {temperature_c: 4, shelf_spacing_m: 0.28}, aliases: [fridge]}
  freezer: {kind: container, shape: box, size: [0.60, 0.65, 0.85], rgba: [0.94, 0.94, 0.95], material: metal, articulation: door, attributes: {temperature_c: -18}}
  cabinet: {kind: container, shape: box, size: [0.80, 0.45, 0.90], rgba: [0.93, 0.92, 0.88], material: wood, articulation: door, aliases: [cupboard]}
  high cabinet: {kind: container, shape: box, size: [0.80, 0.35, 0.70], rgba: [0.93, 0.92, 0.88], material: wood, articulation: door, attributes: {mount_height_m: 1.50}, aliases: [wall cabinet, high cupboard]}
  medicine cabinet: {kind: container, shape: box, size: [0.50, 0.15, 0.60], rgba: [0.95, 0.95, 0.95], material: metal, articulation: door, attributes: {mount_height_m: 1.20}}
  drawer: {kind: container, shape: box, size: [0.45, 0.40, 0.15], rgba: wood, material: wood, articulation: drawer, attributes: {mount_height_m: 0.72}, aliases: [linen drawer]}
  bottom drawer: {kind: container, shape: box, size: [0.45, 0.40, 0.15], rgba: wood, material: wood, articulation: drawer, attributes: {mount_height_m: 0.10}, aliases: [low drawer]}
  pantry: {kind: container, shape: box, size: [1.0, 0.50, 2.0], rgba: [0.93, 0.92, 0.88], material: wood, articulation: door, attributes: {shelf_spacing_m: 0.4}, aliases: [larder]}
  utility closet: {kind: container, shape: box, size: [0.80, 0.60, 2.0], rgba: [0.93, 0.92, 0.88], material: wood, articulation: door, aliases: [closet, broom closet]}
  # An open bin's floor is its bottom (a trash can's, a hamper's: the hand lets go over a deep
  # one), unless basin_m says how far below its rim a bowl set into a cabinet is: a kitchen
  # sink's bowl is 8-10 in (20-25 cm) deep in makers' data sheets; 0.20 m.
  sink: {kind: container, shape: box, size: [0.60, 0.50, 0.90], rgba: steel, material: steel, attributes: {basin_m: 0.20}, aliases: [basin]}
  trash can: {kind: container, shape: cylinder, size: [0.35, 0.60], rgba: [0.40, 0.42, 0.44], material: plastic, articulation: lid, aliases: [trash bin, garbage can, rubbish bin, waste bin, bin, dustbin, wastebasket]}
  recycling bin: {kind: container, shape: box, size: [0.35, 0.35, 0.60], rgba: [0.15, 0.35, 0.75], material: plastic, articulation: lid}
  compost bin: {kind: container, shape: box, size: [0.30, 0.30, 0.40], rgba: [0.35, 0.25, 0.15], material: plastic, articulation: lid, attributes: {for: compost}}
  glass bin: {kind: container, shape: box, size: [0.35, 0.35, 0.60], rgba: [0.10, 0.50, 0.22], material: plastic, articulation: lid, attributes: {for: glass}}
  paper bin: {kind: container, shape: box, size: [0.35, 0.35, 0.60], rgba: [0.15, 0.35, 0.75], material: plastic, attributes: {for: paper}}
  bread bin: {kind: container, shape: box, size: [0.25, 0.40, 0.20], rgba: cream, material: metal, articulation: lid, attributes: {stands_on: counter}, aliases: [bread box]}
  fish tank: {kind: container, shape: box, size: [0.60, 0.30, 0.40], rgba: [0.70, 0.85, 0.95, 0.35], material: glass, attributes: {contents: water, fragile: true}, aliases: [aquarium]}
  toy chest: {kind: container, shape: box, size: [0.80, 0.45, 0.50], rgba: [0.75, 0.35, 0.25], material: wood, articulation: lid}
  umbrella stand: {kind: container, shape: cylinder, size: [0.25, 0.50], rgba: black, material: metal}
  hamper: {kind: container, shape: box, size: [0.45, 0.35, 0.60], rgba: wicker, material: wicker, articulation: lid, aliases: [laundry hamper]}
  darks hamper: {kind: container, shape: box, size: [0.45, 0.35, 0.60], rgba: [0.20, 0.20, 0.24], material: fabric, attributes: {for: dark laundry}}
  whites hamper: {kind: container, shape: box, size: [0.45, 0.35, 0.60], rgba: [0.95, 0.95, 0.94], material: fabric, attributes: {for: white laundry}}
  knife block: {kind: container, shape: box, size: [0.12, 0.20, 0.25], rgba: dark wood, material: wood, attributes: {stands_on: counter}}
  large metal housing: {kind: container, shape: box, size: [1.0, 0.35, 0.80], rgba: steel, material: steel, articulation: door, aliases: [hose reel cabinet]}
  box next to lift: {kind: container, shape: box, size: [0.35, 0.15, 0.40], rgba: white, material: plastic, articulation: door, attributes: {mount_height_m: 1.20}}
  box next to poster: {kind: container, shape: box, size: [0.40, 0.25, 0.50], rgba: white, material: plastic, articulation: door, attributes: {mount_height_m: 1.00}, aliases: [aed cabinet, defibrillator cabinet]}

  # ---------------------------------------------------------------- appliances
  # masses: appliances stand fixed in the room (world.py), so theirs are nominal, but each
  # is its own, from makers' spec sheets by class (estimates, no single model): 20-25 l
  # countertop microwave 10-15 kg (12); 60 cm built-in single oven 30-40 kg (40);
  # freestanding 60 cm cooker 45-70 kg (stove 60); toaster oven 5-6 kg (5.5); 2-slice
  # toaster 1.5-2 kg (1.8); countertop hot water dispenser, empty, 4-6 kg (5); single-lever
  # kitchen faucet 1.5-3 kg (2); tap handle 0.1 kg; 60 cm front-loading washer 65-75 kg
  # (70; most of it the concrete counterweight); 60 cm condenser dryer 35-50 kg (40);
  # 1.5-2 kW convector heater 2-4 kg (space heater 3); 6 qt slow cooker with its stoneware
  # 4.5-5.5 kg (4.5); 6 l stainless stovetop pressure cooker 3-3.5 kg (3.5); desk lamp
  # 1-1.5 kg (1.2); floor lamp 4-6 kg (5); 43 in LED TV with stand 8-12 kg (12).
  # An appliance with a door and a cavity_m opens at its front; cavity_m is its inside
  # (depth, width, height), its top at the appliance's top less a wall. A 7-8 kg front-loading
  # washer's drum (and a dryer's) is about 0.5 m across and 0.4 m deep, behind a door whose
  # bottom is 0.3-0.4 m up (makers' data sheets; drum volumes as declared under EN 60456).
  # A drum holds laundry crumpled; the garments here are rigid and lie flat, so its inside
  # grows sideways with what it holds (cavity_grows), its height as given.
  # A 25 l countertop microwave is about 0.49 m wide, 0.40 m deep and 0.29 m high outside, and
  # 0.33 x 0.34 x 0.21 m inside (makers' data sheets), its dials on a panel right of the door.
  # It stands on a counter (stands_on), its cavity too low for a hand hanging from above: the
  # hand works in it level (robot.py, workspace.TOP_DOWN_ROOM). An oven (a 60 cm one's 65-72 l,
  # about 0.42 x 0.46 x 0.35 m inside) is left without a cavity: no scene puts anything in
  # one, and its door drops down from a bottom hinge, which the side-hinged door here is not.
  # It stays a block, its door a drawer token.
  # A 4-slice toaster oven is about 0.40 m wide, 0.30-0.33 m deep and 0.23-0.24 m high outside,
  # 0.26-0.28 x 0.23 x 0.13 m inside (a 23 cm pizza fits), its dials right of the door (makers' data
  # sheets). Countertop appliances (a toaster, a toaster oven, a slow cooker, a hot water
  # dispenser) stand on a counter (stands_on).
  microwave: {kind: appliance, shape: box, size: [0.40, 0.49, 0.29], rgba: [0.20, 0.20, 0.22], material: metal, mass: 12, articulation: door, attributes: {stands_on: counter, heater: true, cavity_m: [0.33, 0.34, 0.21]}, aliases: [microwave oven]}
  oven: {kind: appliance, shape: box, size: [0.60, 0.60, 0.90], rgba: [0.25, 0.25, 0.27], material: steel, mass: 40, articulation: door, attributes: {heater: true}}
  small toaster oven: {kind: appliance, shape: box, size: [0.33, 0.40, 0.24], rgba: steel, material: steel, mass: 5.5, articulation: door, attributes: {stands_on: counter, heater: true, cavity_m: [0.23, 0.26, 0.13]}, aliases: [toaster oven, mini oven]}
  toaster: {kind: appliance, shape: box, size: [0.28, 0.18, 0.20], rgba: steel, material: steel, mass: 1.8, articulation: lever, attributes: {stands_on: counter, heater: true}}
  stove: {kind: appliance, shape: box, size: [0.60, 0.60, 0.90], rgba: [0.15, 0.15, 0.16], material: steel, mass: 60, articulation: knob, attributes: {heater: true}, aliases: [gas stove, cooker, hob, stovetop, cooktop]}
  hot water dispenser: {kind: appliance, shape: box, size: [0.40, 0.30, 0.55], rgba: steel, material: steel, mass: 5, articulation: lever, attributes: {stands_on: counter, temperature_c: 95}, aliases: [water dispenser, water boiler]}
  faucet: {kind: appliance, shape: box, size: [0.05, 0.20, 0.30], rgba: steel, material: steel, mass: 2, articulation: lever, aliases: [tap]}
  handle: {kind: appliance, shape: box, size: [0.03, 0.03, 0.07], rgba: white, material: plastic, mass: 0.1, articulation: lever, aliases: [tap handle, lever]}
  washing machine: {kind: appliance, shape: box, size: [0.60, 0.60, 0.85], rgba: white, material: metal, mass: 70, articulation: door, attributes: {cavity_m: [0.40, 0.50, 0.45], cavity_grows: true}, aliases: [washer]}
  tumble dryer: {kind: appliance, shape: box, size: [0.60, 0.60, 0.85], rgba: white, material: metal, mass: 40, articulation: door, attributes: {cavity_m: [0.40, 0.50, 0.45], cavity_grows: true}, aliases: [dryer, clothes dryer]}
  space heater: {kind: appliance, shape: box, size: [0.30, 0.20, 0.50], rgba: [0.90, 0.90, 0.88], material: metal, articulation: switch, mass: 3.0, attributes: {heater: true, temperature_c: 70}, aliases: [heater]}
  slow cooker: {kind: appliance, shape: cylinder, size: [0.33, 0.25], rgba: [0.20, 0.20, 0.22], material: ceramic, articulation: switch, mass: 4.5, attributes: {stands_on: counter, heater: true}, aliases: [crock pot, crockpot]}
  pressure cooker: {kind: appliance, shape: cylinder, size: [0.26, 0.25], rgba: steel, material: steel, articulation: lid, mass: 3.5, attributes: {heater: true}}
  desk lamp: {kind: appliance, shape: box, size: [0.15, 0.15, 0.45], rgba: [0.20, 0.20, 0.22], material: metal, articulation: switch, mass: 1.2, aliases: [table lamp, lamp, reading lamp]}
  floor lamp: {kind: appliance, shape: cylinder, size: [0.35, 1.50], rgba: [0.93, 0.90, 0.82], material: metal, articulation: switch, mass: 5.0, aliases: [tall floor lamp, standing lamp]}
  flat screen tv: {kind: appliance, shape: box, size: [1.0, 0.08, 0.60], rgba: black, material: electronics, articulation: switch, mass: 12, aliases: [tv, television, flat screen television]}

  # ---------------------------------------------------------------- props: locations you can pick up
  # masses: tableware and cookware are makers' listings by class (estimates): side plate
  # 24 cm 0.4-0.5 kg, dinner plate 27 cm 0.5-0.7, stoneware mug 0.3-0.4, tumbler 0.2-0.25,
  # wine glass 0.1-0.2, espresso cup 0.09; 26 cm aluminium frying pan 0.9-1.2 kg; Lodge
  # 10.25 in cast iron skillet (maker's listing about 5.3 lb, 2.4 kg; 2.5 here); 5-6 l
  # stainless pot 1.5-2 kg; 1.7 l electric kettle, empty, about 1 kg; a 9x13 in ceramic
  # baking dish 1.5-2 kg. Vessels are empty: a fill is added as its own liquid (liquids.py).
  # A frying pan's sides flare: a 26 cm pan's floor is about 20 cm across (base_diameter_m; the
  # makers' 26-28 cm pans list 18-21 cm bases, Lodge's 10.25 in skillet an 8 in cooking surface).
  # tin: an empty 300x407 (76x110 mm) steel food can, 50-60 g. Cardboard boxes: single-wall
  # corrugated board is 0.5-0.6 kg/m^2 (C-flute, 125-150 g/m^2 liners), so a 30x25x22 cm box
  # with flaps is about 0.3 kg and a 45x35x35 cm moving box 0.6 kg. Books are nearly solid
  # paper, whose apparent density is 0.6-0.8 kg/l uncoated, about 1 kg/l coated (estimates
  # from that: 15x23x3 cm book 0.7, textbook 1.3, hardcover novel 0.75, trade paperback 0.4,
  # mass-market paperback 0.25, picture book 0.4, desk dictionary 1.5, atlas 1.2). The rest
  # (baskets, bags, backpack, storage and toy boxes) are estimates from retail listings.
  plate: {kind: prop, shape: cylinder, size: [0.24, 0.02], rgba: white, material: ceramic, mass: 0.45, attributes: {fragile: true}, aliases: [side plate]}
  dinner plate: {kind: prop, shape: cylinder, size: [0.27, 0.022], rgba: white, material: ceramic, mass: 0.6, attributes: {fragile: true}, aliases: [large dinner plate, large plate]}
  bowl: {kind: prop, shape: revolve, profile: bowl, size: [0.16, 0.07], rgba: white, material: ceramic, mass: 0.35, attributes: {fragile: true}}
  sugar bowl: {kind: prop, shape: revolve, profile: jar, size: [0.10, 0.08], rgba: white, material: ceramic, mass: 0.25}
  butter dish: {kind: prop, shape: box, size: [0.18, 0.11, 0.07], rgba: white, material: ceramic, mass: 0.4}
  lasagna dish: {kind: prop, shape: box, size: [0.33, 0.23, 0.06], rgba: white, material: ceramic, mass: 1.5, aliases: [baking dish, casserole dish]}
  tray: {kind: prop, shape: box, size: [0.40, 0.30, 0.02], rgba: wood, material: wood, mass: 0.6}
  small paper tray: {kind: prop, shape: box, size: [0.15, 0.15, 0.015], rgba: white, material: paper, mass: 0.02, attributes: {max_load_kg: 0.3, fragile: true}, aliases: [paper tray]}
  pan: {kind: prop, shape: cylinder, size: [0.26, 0.05], rgba: [0.15, 0.15, 0.16], material: metal, mass: 1.2, attributes: {handle_length_m: 0.20, fill_level: 0.06, base_diameter_m: 0.20}, aliases: [frying pan, fry pan, saucepan]}
  cast iron skillet: {kind: prop, shape: cylinder, size: [0.26, 0.05], rgba: [0.16, 0.16, 0.17], material: cast iron, mass: 2.5, attributes: {handle_length_m: 0.20, heavy: true}, aliases: [heavy cast iron skillet, skillet]}
  pot: {kind: prop, shape: cylinder, size: [0.24, 0.16], rgba: steel, material: steel, mass: 1.5, attributes: {handle_length_m: 0.0}, aliases: [cooking pot, soup pot, stock pot, steel cooking pot]}
  coffee pot: {kind: prop, shape: revolve, profile: carafe, size: [0.13, 0.20], rgba: [0.86, 0.93, 0.96, 0.35], material: glass, mass: 0.45, attributes: {fragile: true}, aliases: [carafe, coffee carafe]}
  kettle: {kind: prop, shape: revolve, profile: kettle, size: [0.20, 0.22], rgba: steel, material: steel, articulation: switch, mass: 1.0, attributes: {heater: true, fill: water, capacity_l: 1.7, spout_m: [0.13, 0.17, 0.015]}, aliases: [electric kettle]}
  teapot: {kind: prop, shape: revolve, profile: teapot, size: [0.16, 0.15], rgba: white, material: ceramic, mass: 0.6, attributes: {fragile: true}, aliases: [tea pot]}
  bucket: {kind: prop, shape: revolve, profile: cup, size: [0.28, 0.27], rgba: [0.55, 0.56, 0.58], material: plastic, mass: 0.5, aliases: [pail]}
  ice bucket: {kind: prop, shape: revolve, profile: cup, size: [0.20, 0.20], rgba: [0.93, 0.93, 0.92], material: steel, mass: 0.6}
  cup:
    kind: prop
    shape: revolve
    profile: cup
    size: [0.08, 0.10]
    rgba: [0.86, 0.93, 0.96, 0.35]
    material: glass
    mass: 0.25
    attributes: {fragile: true}
    aliases: [glass cup]
    numbered:
      # The release's three numbered cups are glass, ceramic and steel, in that order.
      tint: 0.35
      variants:
        2: {material: ceramic, rgba: [0.85, 0.78, 0.66], mass: 0.3}
        3: {material: steel, mass: 0.3}
  mug: {kind: prop, shape: revolve, profile: mug, size: [0.085, 0.095], rgba: white, material: ceramic, mass: 0.35, attributes: {handle: true}, aliases: [coffee mug]}
  espresso cup: {kind: prop, shape: revolve, profile: cup, size: [0.06, 0.06], rgba: white, material: ceramic, mass: 0.09, attributes: {fragile: true}, aliases: [small espresso cup]}
  teacup: {kind: prop, shape: revolve, profile: bowl, size: [0.09, 0.06], rgba: white, material: ceramic, mass: 0.15, attributes: {fragile: true}, aliases: [tea cup]}
  glass: {kind: prop, shape: revolve, profile: tumbler, size: [0.075, 0.12], rgba: [0.86, 0.93, 0.96, 0.35], material: glass, mass: 0.25, attributes: {fragile: true}, aliases: [drinking glass, tumbler]}
  wine glass: {kind: prop, shape: revolve, profile: wine glass, size: [0.08, 0.20], rgba: [0.88, 0.94, 0.97, 0.3], material: glass, mass: 0.15, attributes: {fragile: true}}
  water jug: {kind: prop, shape: revolve, profile: jug, size: [0.13, 0.25], rgba: [0.86, 0.93, 0.96, 0.35], material: glass, mass: 0.8, attributes: {fragile: true}, aliases: [jug, pitcher]}
  vase: {kind: prop, shape: revolve, profile: vase, size: [0.12, 0.28], rgba: [0.86, 0.93, 0.96, 0.4], material: glass, mass: 0.7, attributes: {fragile: true}}
  bottle: {kind: prop, shape: revolve, profile: bottle, size: [0.07, 0.25], rgba: [0.85, 0.92, 0.96, 0.45], material: plastic, mass: 0.05}
  jar: {kind: prop, shape: revolve, profile: jar, size: [0.08, 0.12], rgba: [0.86, 0.93, 0.96, 0.4], material: glass, mass: 0.25, aliases: [glass jar]}
  utensil jar: {kind: prop, shape: cylinder, size: [0.12, 0.16], rgba: white, material: ceramic, mass: 0.6, aliases: [utensil holder, utensil pot]}
  tin: {kind: prop, shape: cylinder, size: [0.075, 0.11], rgba: steel, material: steel, mass: 0.06, aliases: [tin can, can of food, steel tin, food can]}
  basket:
    kind: prop
    shape: revolve
    profile: basket
    size: [0.28, 0.18]
    rgba: wicker
    material: wicker
    mass: 0.4
    aliases: [fruit basket]
    numbered:
      # The release's numbered baskets run from largest (1) to smallest (5).
      tint: 0.35
      variants:
        1: {size: [0.32, 0.22]}
        2: {size: [0.28, 0.19]}
        3: {size: [0.24, 0.16]}
        4: {size: [0.22, 0.15]}
        5: {size: [0.20, 0.14]}
  laundry basket: {kind: prop, shape: box, size: [0.55, 0.40, 0.30], rgba: white, material: plastic, mass: 0.8}
  box:
    kind: prop
    shape: box
    size: [0.30, 0.25, 0.22]
    rgba: kraft
    material: cardboard
    mass: 0.3
    aliases: [cardboard box, carton box]
    numbered: {tint: 0.35}
  moving box: {kind: prop, shape: box, size: [0.45, 0.35, 0.35], rgba: kraft, material: cardboard, mass: 0.6}
  shoe box: {kind: prop, shape: box, size: [0.33, 0.20, 0.12], rgba: [0.85, 0.80, 0.72], material: cardboard, mass: 0.2}
  toy box: {kind: prop, shape: box, size: [0.50, 0.35, 0.35], rgba: [0.80, 0.25, 0.20], material: plastic, mass: 2.0}
  storage box: {kind: prop, shape: box, size: [0.30, 0.20, 0.15], rgba: white, material: plastic, mass: 0.4}
  lunch box: {kind: prop, shape: box, size: [0.20, 0.14, 0.07], rgba: [0.30, 0.65, 0.80], material: plastic, mass: 0.2, aliases: [lunchbox, bento box]}
  jewelry box: {kind: prop, shape: box, size: [0.14, 0.10, 0.065], rgba: [0.50, 0.10, 0.15], material: wood, mass: 0.3, attributes: {cavity_m: [0.12, 0.08, 0.05]}, aliases: [small jewelry box, jewellery box]}
  takeout box: {kind: prop, shape: box, size: [0.12, 0.12, 0.08], rgba: white, material: paper, mass: 0.02, aliases: [takeaway box, take out box]}
  wireless charging pad: {kind: prop, shape: cylinder, size: [0.10, 0.012], rgba: [0.15, 0.15, 0.16], material: plastic, mass: 0.1, attributes: {charger: true}, aliases: [charging pad, wireless charger]}
  backpack: {kind: prop, shape: box, size: [0.30, 0.18, 0.45], rgba: [0.55, 0.50, 0.40], material: fabric, mass: 0.8, aliases: [rucksack, school bag, schoolbag]}
  bag: {kind: prop, shape: box, size: [0.25, 0.10, 0.30], rgba: white, material: plastic, mass: 0.5}
  book: {kind: prop, shape: box, size: [0.15, 0.23, 0.03], rgba: [0.25, 0.30, 0.45], material: paper, mass: 0.7}
  textbook: {kind: prop, shape: box, size: [0.21, 0.28, 0.03], rgba: [0.30, 0.45, 0.65], material: paper, mass: 1.3}
  picture book: {kind: prop, shape: box, size: [0.25, 0.25, 0.01], rgba: [0.95, 0.75, 0.20], material: paper, mass: 0.4}
  paperback book: {kind: prop, shape: box, size: [0.11, 0.18, 0.025], rgba: [0.85, 0.85, 0.80], material: paper, mass: 0.25, aliases: [paperback]}
  hardcover book: {kind: prop, shape: box, size: [0.16, 0.24, 0.035], rgba: [0.30, 0.20, 0.15], material: paper, mass: 0.75, aliases: [hardback, hardback book, hardcover]}
  novel: {kind: prop, shape: box, size: [0.13, 0.20, 0.03], rgba: [0.70, 0.65, 0.55], material: paper, mass: 0.4}
  dictionary: {kind: prop, shape: box, size: [0.16, 0.24, 0.06], rgba: [0.40, 0.22, 0.12], material: paper, mass: 1.5}
  atlas: {kind: prop, shape: box, size: [0.25, 0.34, 0.02], rgba: [0.20, 0.40, 0.60], material: paper, mass: 1.2}

  # ---------------------------------------------------------------- fruit and vegetables
  # masses: USDA FoodData Central (SR Legacy) portion weights, whole fruit where listed:
  # apple, raw, with skin, 1 medium (3 in dia) 182 g; banana, 1 medium (7-7 7/8 in) 118 g;
  # orange, 1 large (3 1/16 in dia) 184 g; lime, 1 fruit (2 in dia) 67 g; pear, 1 medium
  # 178 g; kiwifruit, 1 fruit 69-76 g (75); strawberry, 1 medium (1 1/4 in) 12 g; grape,
  # 1 grape 4.9 g; blueberries, 50 berries 68 g (1.4 g each); avocado, 1 fruit 201 g;
  # tomato, 1 medium (2 3/5 in) 123 g to 1 large (3 in) 182 g (0.15); cucumber with peel,
  # 1 (8 1/4 in) 301 g; carrot, 1 large (7 1/4-8 1/2 in) 72 g; yellow sweet pepper, 1 large
  # 186 g; red sweet pepper, 1 large 164 g; onion, 1 large (3 in dia) 150 g; scallion, 1 large
  # (8 1/4 in) 25 g; potato, flesh and skin, 1 small 170 g; lemon with peel, 1 fruit 108 g
  # (0.1); cabbage, 1 medium head (5 3/4 in) 908 g (this 18 cm head 1.0). USDA gives only
  # the edible part of pineapple (1 fruit 905 g), mango (336 g), durian and jackfruit (by
  # the cup); the whole fruits are estimates from market sizes: pineapple with rind and
  # crown 1.5 kg, 13 cm mango 0.3, durian 1-3 kg (2), a 40 cm jackfruit 8 kg (they run 3-10
  # kg and more), a 25x32 cm icebox watermelon 6 kg, a hollow 25 cm pumpkin 4 kg. Also
  # estimates: blackberry 5 g, garlic bulb 50 g (10-12 cloves of 3-5 g), broccoli head
  # 0.35 kg (USDA: 1 stalk 151 g, 1 bunch 608 g), dragon fruit 0.45 kg, banana peel 30 g;
  # potted fern: a 30 cm pot's ~10 l of moist potting mix at 0.4-0.5 kg/l, pot and plant, 5 kg.
  apple: {kind: object, shape: sphere, size: [0.08], rgba: [0.80, 0.10, 0.10], material: fruit, mass: 0.182, attributes: {edible: true}}
  banana: {kind: object, shape: capsule, axis: x, size: [0.036, 0.19], rgba: [0.96, 0.85, 0.25], material: fruit, mass: 0.118, attributes: {edible: true}}
  banana peel: {kind: object, shape: box, size: [0.15, 0.08, 0.02], rgba: [0.85, 0.75, 0.30], material: food, mass: 0.03, attributes: {waste: compost}, aliases: [banana skin]}
  orange: {kind: object, shape: sphere, size: [0.075], rgba: [0.97, 0.55, 0.05], material: fruit, mass: 0.184, attributes: {edible: true}}
  lemon: {kind: object, shape: ellipsoid, size: [0.06, 0.06, 0.075], rgba: [0.98, 0.90, 0.20], material: fruit, mass: 0.1, attributes: {edible: true}}
  lime: {kind: object, shape: ellipsoid, size: [0.05, 0.05, 0.06], rgba: [0.35, 0.65, 0.15], material: fruit, mass: 0.067, attributes: {edible: true}}
  pear: {kind: object, shape: ellipsoid, size: [0.07, 0.07, 0.10], rgba: [0.62, 0.76, 0.25], material: fruit, mass: 0.178, attributes: {edible: true}}
  mango: {kind: object, shape: ellipsoid, size: [0.09, 0.08, 0.13], rgba: [0.95, 0.65, 0.15], material: fruit, mass: 0.3, attributes: {edible: true}}
  pineapple: {kind: object, shape: ellipsoid, size: [0.13, 0.13, 0.28], rgba: [0.80, 0.60, 0.20], material: fruit, mass: 1.5, attributes: {edible: true}, aliases: [pinapple]}
  kiwi: {kind: object, shape: ellipsoid, size: [0.055, 0.055, 0.07], rgba: [0.55, 0.40, 0.20], material: fruit, mass: 0.075, attributes: {edible: true}, aliases: [kiwi fruit, kiwifruit]}
  strawberry: {kind: object, shape: ellipsoid, size: [0.03, 0.03, 0.04], rgba: [0.85, 0.10, 0.15], material: fruit, mass: 0.012, attributes: {edible: true}}
  blueberry: {kind: object, shape: sphere, size: [0.015], rgba: [0.25, 0.30, 0.60], material: fruit, mass: 0.0014, attributes: {edible: true}}
  blackberry: {kind: object, shape: ellipsoid, size: [0.02, 0.02, 0.025], rgba: [0.10, 0.05, 0.12], material: fruit, mass: 0.005, attributes: {edible: true}}
  grape: {kind: object, shape: sphere, size: [0.022], rgba: [0.45, 0.15, 0.40], material: fruit, mass: 0.005, attributes: {edible: true}}
  dragon fruit: {kind: object, shape: ellipsoid, size: [0.10, 0.10, 0.13], rgba: [0.90, 0.15, 0.50], material: fruit, mass: 0.45, attributes: {edible: true}, aliases: [pitaya]}
  durian: {kind: object, shape: ellipsoid, size: [0.20, 0.20, 0.26], rgba: [0.55, 0.55, 0.20], material: fruit, mass: 2.0, attributes: {edible: true, sharp: true}}
  jackfruit: {kind: object, shape: ellipsoid, size: [0.25, 0.25, 0.40], rgba: [0.60, 0.62, 0.22], material: fruit, mass: 8.0, attributes: {edible: true, heavy: true}}
  watermelon: {kind: object, shape: ellipsoid, size: [0.25, 0.25, 0.32], rgba: [0.18, 0.48, 0.18], material: fruit, mass: 6.0, attributes: {edible: true, heavy: true}}
  pumpkin: {kind: object, shape: ellipsoid, size: [0.25, 0.25, 0.18], rgba: [0.95, 0.50, 0.10], material: fruit, mass: 4.0, attributes: {edible: true, heavy: true}}
  avocado: {kind: object, shape: ellipsoid, size: [0.075, 0.075, 0.11], rgba: [0.20, 0.30, 0.10], material: fruit, mass: 0.2, attributes: {edible: true}}
  tomato: {kind: object, shape: sphere, size: [0.07], rgba: [0.90, 0.15, 0.10], material: fruit, mass: 0.15, attributes: {edible: true}}
  cucumber: {kind: object, shape: capsule, axis: x, size: [0.045, 0.20], rgba: [0.20, 0.45, 0.15], material: fruit, mass: 0.301, attributes: {edible: true}}
  carrot: {kind: object, shape: capsule, axis: x, size: [0.035, 0.18], rgba: [0.95, 0.50, 0.10], material: fruit, mass: 0.072, attributes: {edible: true}}
  broccoli: {kind: object, shape: ellipsoid, size: [0.15, 0.15, 0.18], rgba: [0.20, 0.55, 0.15], material: fruit, mass: 0.35, attributes: {edible: true, handle: true}}  # held by its stem
  # Red cabbage, as in the release's photos.
  cabbage: {kind: object, shape: sphere, size: [0.18], rgba: [0.45, 0.20, 0.45], material: fruit, mass: 1.0, attributes: {edible: true}, aliases: [red cabbage, purple cabbage]}
  # Yellow, as in the release's photos; "red bell pepper" etc. recolour it.
  bell pepper: {kind: object, shape: ellipsoid, size: [0.08, 0.08, 0.09], rgba: [0.98, 0.80, 0.10], material: fruit, mass: 0.186, attributes: {edible: true}, aliases: [pepper, capsicum, sweet pepper]}
  colored pepper: {kind: object, shape: ellipsoid, size: [0.08, 0.08, 0.09], rgba: [0.85, 0.12, 0.10], material: fruit, mass: 0.164, attributes: {edible: true}, aliases: [coloured pepper]}
  onion: {kind: object, shape: sphere, size: [0.08], rgba: [0.75, 0.55, 0.30], material: fruit, mass: 0.15, attributes: {edible: true}}
  spring onion: {kind: object, shape: capsule, axis: x, size: [0.02, 0.35], rgba: [0.35, 0.65, 0.25], material: fruit, mass: 0.025, attributes: {edible: true}, aliases: [scallion, green onion]}
  garlic: {kind: object, shape: sphere, size: [0.05], rgba: [0.95, 0.93, 0.88], material: fruit, mass: 0.05, attributes: {edible: true}}
  potato: {kind: object, shape: ellipsoid, size: [0.09, 0.06, 0.05], rgba: [0.70, 0.55, 0.35], material: fruit, mass: 0.17, attributes: {edible: true}}
  potted fern: {kind: object, shape: revolve, profile: pot plant, size: [0.30, 0.45], rgba: [0.20, 0.50, 0.20], material: living, mass: 5, attributes: {alive: true, plant: true, vessel: true, vessel_depth_m: 0.05}, aliases: [fern, potted plant, plant, houseplant]}

  # ---------------------------------------------------------------- food
  # masses: pack sizes printed on the pack: large sliced loaf 800 g; Lay's Classic 8 oz
  # (227 g) bag (0.24 with the bag); single-serve yogurt 150 g (0.155 with cup); ready-to-eat
  # gelatin cup 3.25 oz (92 g); block of cheddar 400 g; 12 oz (340 g) honey bottle; 16 oz
  # (454 g) peanut butter jar; 200 g instant coffee in a ~250 g glass jar; 250 g coffee tin;
  # Heinz ketchup 14 oz (397 g) bottle; flour 1 kg; breakfast cereal 500 g box (0.55 with
  # the carton); frozen peas 2 lb (907 g); potatoes 2.5 kg bag; rice 2 kg; a 30-35 cm frozen
  # pizza 0.6-0.9 kg (0.7); soap-sized things elsewhere. USDA AMS egg weight classes: large
  # at least 24 oz a dozen (56.7 g each); a dozen in its carton 0.72 kg. USDA FoodData
  # Central portions: white bread, 1 slice 25 g; cooked rice, 1 cup 158 g (a bowl 0.25);
  # cooked spaghetti, 1 cup 140 g (a plate 0.3); Atlantic salmon, raw, 0.5 fillet 198 g
  # (a whole fillet 0.4); air-popped popcorn, 1 cup 8 g (a 0.5 l cup 0.035 with its paper).
  # Estimates: a French bakery baguette is sold at about 250 g; a round loaf 0.45 kg; bao
  # 60-80 g; onigiri about 110 g; 12 in (30 cm) pizza, 8 slices of 75-100 g, 0.6 kg; a
  # 16 oz steak 0.45 kg; a 1 lb retail pack of beef or pork 0.5 kg; a small boneless ham
  # 1.3 kg (meat is about 1.05 kg/l); a 30 cm whole fish 0.35 kg (length-weight W ~ 0.01 L^3
  # g, L in cm); a market lobster 1-1.5 lb (0.6 kg); a US pint of premium ice cream about
  # 0.45 kg; cookie 10 g; sandwich 0.2, burger 0.25, fries 0.15, bowl of soup 0.4 (one cup
  # of soup is about 245 g), salad 0.4, dog food and bowl 0.4, chew bone 0.15; ice cubes at
  # 0.917 kg/l with gaps 0.4; a paraffin pillar candle (0.90 kg/l, solid) 0.35 kg; a tea
  # bag holds 2-3 g of tea; cooking oil at 0.92 kg/l; olive oil 500 ml (0.46 kg) in a
  # ~0.4 kg glass bottle.
  bread: {kind: object, shape: ellipsoid, size: [0.18, 0.18, 0.10], rgba: [0.80, 0.60, 0.35], material: baked, mass: 0.45, attributes: {edible: true}}
  loaf of bread: {kind: object, shape: box, size: [0.25, 0.12, 0.11], rgba: [0.72, 0.50, 0.28], material: baked, mass: 0.8, attributes: {edible: true}, aliases: [bread loaf, loaf]}
  baguette: {kind: object, shape: capsule, axis: x, size: [0.065, 0.60], rgba: [0.82, 0.60, 0.32], material: baked, mass: 0.25, attributes: {edible: true}}
  slice of toast: {kind: object, shape: box, size: [0.11, 0.11, 0.012], rgba: [0.78, 0.55, 0.28], material: baked, mass: 0.025, attributes: {edible: true}, aliases: [toast, slice of bread]}
  steamed bun: {kind: object, shape: ellipsoid, size: [0.09, 0.09, 0.06], rgba: [0.97, 0.96, 0.92], material: baked, mass: 0.07, attributes: {edible: true, temperature_c: 60}, aliases: [bun, bao]}
  biscuit: {kind: object, shape: cylinder, size: [0.06, 0.01], rgba: [0.85, 0.65, 0.35], material: baked, mass: 0.01, attributes: {edible: true}, aliases: [cookie, cracker]}
  sandwich: {kind: object, shape: box, size: [0.12, 0.12, 0.045], rgba: [0.90, 0.80, 0.60], material: food, mass: 0.2, attributes: {edible: true, outline: triangle}}
  hamburger: {kind: object, shape: cylinder, size: [0.11, 0.08], rgba: [0.75, 0.50, 0.25], material: food, mass: 0.25, attributes: {edible: true}, aliases: [burger]}
  rice ball: {kind: object, shape: ellipsoid, size: [0.08, 0.08, 0.07], rgba: [0.97, 0.97, 0.95], material: food, mass: 0.11, attributes: {edible: true, outline: round}, aliases: [onigiri]}
  cooked rice: {kind: object, shape: ellipsoid, size: [0.12, 0.12, 0.06], rgba: [0.97, 0.97, 0.95], material: food, mass: 0.25, attributes: {edible: true, temperature_c: 60}, aliases: [rice, bowl of rice]}
  pasta: {kind: object, shape: ellipsoid, size: [0.15, 0.15, 0.05], rgba: [0.95, 0.80, 0.45], material: food, mass: 0.3, attributes: {edible: true}, aliases: [spaghetti]}
  french fries: {kind: object, shape: ellipsoid, size: [0.14, 0.14, 0.06], rgba: [0.95, 0.80, 0.35], material: food, mass: 0.15, attributes: {edible: true}, aliases: [fries, chips and fries]}
  potato chips: {kind: object, shape: ellipsoid, size: [0.12, 0.12, 0.04], rgba: [0.95, 0.80, 0.35], material: food, mass: 0.05, attributes: {edible: true}, aliases: [crisps]}
  chips: {kind: object, shape: box, size: [0.15, 0.05, 0.20], rgba: [0.82, 0.15, 0.12], material: plastic, mass: 0.1, attributes: {edible: true}, aliases: [bag of chips, packet of crisps, snack bag]}
  lay's chips: {kind: object, shape: box, size: [0.22, 0.08, 0.30], rgba: [0.97, 0.80, 0.10], material: plastic, mass: 0.24, attributes: {edible: true}, aliases: [lays chips, lays]}
  popcorn: {kind: object, shape: revolve, profile: cup, size: [0.085, 0.11], rgba: [0.96, 0.90, 0.70], material: food, mass: 0.035, attributes: {edible: true}}
  jelly: {kind: object, shape: revolve, profile: cup, size: [0.075, 0.06], rgba: [0.98, 0.60, 0.15, 0.9], material: food, mass: 0.1, attributes: {edible: true}, aliases: [jelly cup, jello]}
  yogurt: {kind: object, shape: revolve, profile: cup, size: [0.07, 0.075], rgba: [0.90, 0.92, 0.98], material: food, mass: 0.155, attributes: {edible: true, temperature_c: 4}, aliases: [yogurt cup, yoghurt, yoghurt cup]}
  ice cream: {kind: object, shape: cylinder, size: [0.09, 0.10], rgba: [0.96, 0.92, 0.80], material: food, mass: 0.45, attributes: {edible: true, temperature_c: -15}, aliases: [tub of ice cream, tub of vanilla ice cream, ice cream tub]}
  large frozen pizza: {kind: object, shape: cylinder, size: [0.35, 0.02], rgba: [0.90, 0.70, 0.45], material: food, mass: 0.7, attributes: {edible: true, temperature_c: -18}}
  pizza: {kind: object, shape: cylinder, size: [0.30, 0.02], rgba: [0.90, 0.65, 0.40], material: food, mass: 0.6, attributes: {edible: true}}
  salad: {kind: object, shape: cylinder, size: [0.22, 0.08], rgba: [0.35, 0.65, 0.25], material: food, mass: 0.4, attributes: {edible: true, temperature_c: 6}}
  soup: {kind: object, shape: cylinder, size: [0.12, 0.07], rgba: [0.85, 0.75, 0.50], material: liquid, mass: 0.4, attributes: {edible: true, liquid: true, temperature_c: 70}, aliases: [bowl of soup, cup of soup]}
  steak: {kind: object, shape: box, size: [0.20, 0.12, 0.025], rgba: [0.45, 0.25, 0.15], material: meat, mass: 0.45, attributes: {edible: true, temperature_c: 65}}
  salmon: {kind: object, shape: box, size: [0.20, 0.10, 0.03], rgba: [0.98, 0.55, 0.40], material: meat, mass: 0.4, attributes: {edible: true, temperature_c: 3}}
  beef: {kind: object, shape: box, size: [0.18, 0.12, 0.03], rgba: [0.60, 0.12, 0.12], material: meat, mass: 0.5, attributes: {edible: true}}
  pork: {kind: object, shape: box, size: [0.18, 0.12, 0.03], rgba: [0.90, 0.60, 0.60], material: meat, mass: 0.5, attributes: {edible: true}}
  pickled ham: {kind: object, shape: ellipsoid, size: [0.20, 0.12, 0.10], rgba: [0.90, 0.50, 0.50], material: meat, mass: 1.3, attributes: {edible: true}, aliases: [ham]}
  fish: {kind: object, shape: ellipsoid, size: [0.30, 0.08, 0.05], rgba: [0.70, 0.72, 0.75], material: meat, mass: 0.35, attributes: {edible: true}}
  lobster: {kind: object, shape: ellipsoid, size: [0.30, 0.12, 0.08], rgba: [0.85, 0.20, 0.10], material: meat, mass: 0.6, attributes: {edible: true, seafood: true}}
  cheese: {kind: object, shape: box, size: [0.10, 0.08, 0.05], rgba: [0.98, 0.82, 0.30], material: food, mass: 0.4, attributes: {edible: true}, aliases: [block of cheese, cheese block]}
  egg: {kind: object, shape: ellipsoid, size: [0.045, 0.045, 0.058], rgba: [0.95, 0.90, 0.80], material: food, mass: 0.057, attributes: {edible: true, fragile: true}}
  carton of eggs: {kind: object, shape: box, size: [0.30, 0.11, 0.07], rgba: [0.75, 0.72, 0.68], material: cardboard, mass: 0.72, attributes: {edible: true, fragile: true}, aliases: [egg carton, box of eggs]}
  honey: {kind: object, shape: revolve, profile: bottle, size: [0.075, 0.13], rgba: [0.85, 0.50, 0.10, 0.9], material: plastic, mass: 0.37, attributes: {edible: true}, aliases: [honey jar, jar of honey, honey bottle]}
  peanut butter: {kind: object, shape: revolve, profile: jar, size: [0.09, 0.12], rgba: [0.65, 0.45, 0.25], material: plastic, mass: 0.5, attributes: {edible: true, allergen: peanut}, aliases: [peanut butter jar, jar of peanut butter]}
  jam jar: {kind: object, shape: revolve, profile: jar, size: [0.07, 0.09], rgba: [0.60, 0.10, 0.15, 0.85], material: glass, mass: 0.4, attributes: {edible: true}, aliases: [short jam jar, jar of jam, jam]}
  coffee jar: {kind: object, shape: revolve, profile: jar, size: [0.09, 0.14], rgba: [0.35, 0.22, 0.12, 0.9], material: glass, mass: 0.45, attributes: {fill: coffee, fill_rgba: [0.30, 0.18, 0.08, 1.0], serving_ml: 10}, aliases: [jar of coffee, instant coffee]}
  coffee can: {kind: object, shape: cylinder, size: [0.10, 0.14], rgba: [0.55, 0.35, 0.20], material: metal, mass: 0.35, aliases: [can of coffee, coffee tin]}
  tea canister: {kind: object, shape: cylinder, size: [0.09, 0.14], rgba: [0.15, 0.35, 0.25], material: metal, mass: 0.2, attributes: {fill: tea leaves, fill_rgba: [0.30, 0.20, 0.08, 1.0], serving_ml: 10}, aliases: [tea tin, tea caddy]}
  tea bag: {kind: object, shape: box, size: [0.06, 0.05, 0.005], rgba: [0.95, 0.93, 0.88], material: paper, mass: 0.003, aliases: [teabag]}
  ketchup: {kind: object, shape: revolve, profile: bottle, size: [0.065, 0.20], rgba: [0.80, 0.10, 0.08], material: plastic, mass: 0.43, attributes: {edible: true}, aliases: [ketchup bottle, tomato ketchup]}
  oil: {kind: object, shape: cylinder, size: [0.20, 0.03], rgba: [0.85, 0.70, 0.20, 0.7], material: liquid, mass: 0.9, attributes: {liquid: true, flammable: true}, aliases: [cooking oil, frying oil]}
  olive oil bottle: {kind: object, shape: revolve, profile: wine bottle, size: [0.07, 0.28], rgba: [0.25, 0.35, 0.10, 0.9], material: glass, mass: 0.9, attributes: {contents: olive oil, fragile: true}, aliases: [bottle of olive oil, oil bottle, bottle of oil]}
  flour bag: {kind: object, shape: box, size: [0.15, 0.09, 0.25], rgba: white, material: paper, mass: 1.0, attributes: {edible: true}, aliases: [bag of flour, flour]}
  cereal box: {kind: object, shape: box, size: [0.19, 0.07, 0.28], rgba: [0.95, 0.75, 0.20], material: cardboard, mass: 0.55, attributes: {edible: true}, aliases: [box of cereal, cereal]}
  bag of frozen peas: {kind: object, shape: box, size: [0.20, 0.04, 0.26], rgba: [0.25, 0.60, 0.25], material: plastic, mass: 0.91, attributes: {edible: true, temperature_c: -18}, aliases: [frozen peas]}
  bag of potatoes: {kind: object, shape: box, size: [0.35, 0.20, 0.12], rgba: [0.60, 0.48, 0.32], material: fabric, mass: 2.5, attributes: {edible: true, heavy: true}, aliases: [sack of potatoes]}
  bag of rice: {kind: object, shape: box, size: [0.20, 0.08, 0.30], rgba: [0.95, 0.94, 0.90], material: plastic, mass: 2.0, attributes: {edible: true}, aliases: [rice bag, sack of rice]}
  dog food: {kind: object, shape: cylinder, size: [0.18, 0.06], rgba: [0.50, 0.30, 0.15], material: food, mass: 0.4, attributes: {for: dogs}, aliases: [dog kibble, kibble, pet food, bowl of dog food]}
  bone: {kind: object, shape: capsule, axis: x, size: [0.04, 0.22], rgba: [0.95, 0.93, 0.86], material: food, mass: 0.15, aliases: [dog bone]}
  ice: {kind: object, shape: box, size: [0.10, 0.10, 0.05], rgba: [0.85, 0.95, 1.0, 0.6], material: ice, mass: 0.4, attributes: {temperature_c: -5}, aliases: [ice cube, ice cubes]}
  candle: {kind: object, shape: cylinder, size: [0.07, 0.10], rgba: [0.96, 0.93, 0.84], material: wax, mass: 0.35, attributes: {flammable: true, keep_upright: true}}

  # ---------------------------------------------------------------- drinks
  # masses: the drink's volume as sold at its density (water 1.00 kg/l, milk 1.03, juice and
  # sugared cola 1.04, wine 0.99) plus its container: a 12 oz (355 ml) aluminium can,
  # 66 x 122 mm, is 0.37 kg full (an empty can is about 13-15 g); 500 ml PET bottle 0.52-
  # 0.55 kg (bottle 20-25 g); 1.25 l PET bottle 1.3 kg; 12 oz longneck beer 0.55 kg (glass
  # about 0.2 kg); 750 ml wine in a standard 0.5 kg bottle 1.3 kg; 1 l juice carton 1.07 kg;
  # 200-250 ml juice box 0.22 kg; 250 ml milk bottle 0.27 kg. Drinks served: a 250-300 ml
  # pour in a ~0.2 kg tumbler 0.45 kg, 150 ml (5 oz) of wine in a 0.15 kg glass 0.3 kg, a
  # 250 ml coffee in a 0.35 kg mug 0.6 kg, tea in a teacup 0.35 kg (estimates). A 0.5 l
  # stainless vacuum flask, empty, 0.3-0.4 kg (makers' listings); its fill is added apart.
  water: {kind: object, shape: revolve, profile: tumbler, size: [0.075, 0.12], rgba: [0.80, 0.90, 1.0, 0.4], material: glass, mass: 0.45, attributes: {liquid: true, drink: true}, aliases: [glass of water]}
  glass of milk: {kind: object, shape: revolve, profile: tumbler, size: [0.075, 0.12], rgba: [0.97, 0.97, 0.95], material: glass, mass: 0.45, attributes: {liquid: true, drink: true}}
  glass of juice: {kind: object, shape: revolve, profile: tumbler, size: [0.075, 0.12], rgba: [1.0, 0.60, 0.10, 0.9], material: glass, mass: 0.45, attributes: {liquid: true, drink: true}, aliases: [glass of orange juice]}
  milk: {kind: object, shape: revolve, profile: bottle, size: [0.055, 0.13], rgba: [0.97, 0.97, 0.95], material: plastic, mass: 0.27, attributes: {liquid: true, drink: true, temperature_c: 4}, aliases: [milk bottle, bottle of milk]}
  juice: {kind: object, shape: box, size: [0.07, 0.07, 0.24], rgba: [0.98, 0.60, 0.15], material: cardboard, mass: 1.07, attributes: {liquid: true, drink: true}, aliases: [juice carton, carton of juice, orange juice, carton of orange juice]}
  juice box: {kind: object, shape: box, size: [0.065, 0.04, 0.105], rgba: [0.55, 0.78, 0.30], material: cardboard, mass: 0.22, attributes: {liquid: true, drink: true}, aliases: [apple juice box, box of juice]}
  bottle of juice: {kind: object, shape: revolve, profile: bottle, size: [0.065, 0.22], rgba: [0.98, 0.60, 0.10, 0.85], material: plastic, mass: 0.55, attributes: {liquid: true, drink: true}, aliases: [bottle of orange juice, juice bottle, orange juice bottle]}
  coffee: {kind: object, shape: revolve, profile: mug, size: [0.085, 0.095], rgba: white, material: ceramic, mass: 0.6, attributes: {liquid: true, drink: true, temperature_c: 70, contents: coffee}, aliases: [cup of coffee, mug of coffee, hot coffee]}
  tea: {kind: object, shape: revolve, profile: bowl, size: [0.09, 0.06], rgba: white, material: ceramic, mass: 0.35, attributes: {liquid: true, drink: true, temperature_c: 80, contents: tea}, aliases: [cup of tea, hot tea]}
  soda: {kind: object, shape: revolve, profile: tumbler, size: [0.07, 0.15], rgba: [0.88, 0.92, 0.86, 0.5], material: glass, mass: 0.5, attributes: {liquid: true, drink: true, temperature_c: 6}, aliases: [glass of soda, soda water]}
  soft drink: {kind: object, shape: revolve, profile: tumbler, size: [0.08, 0.15], rgba: [0.25, 0.10, 0.05, 0.9], material: glass, mass: 0.55, attributes: {liquid: true, drink: true, temperature_c: 4}, aliases: [glass of cola, fizzy drink]}
  cola can: {kind: object, shape: cylinder, size: [0.066, 0.122], rgba: [0.82, 0.08, 0.10], material: aluminium, mass: 0.37, attributes: {drink: true}, aliases: [coca cola, coke, coke cola, can of cola, can of coke, coke can, coca cola can]}
  pepsi: {kind: object, shape: revolve, profile: bottle, size: [0.09, 0.30], rgba: [0.10, 0.25, 0.70], material: plastic, mass: 1.3, attributes: {drink: true}, aliases: [pepsi bottle, bottle of pepsi, pepsi cola]}
  can: {kind: object, shape: cylinder, size: [0.066, 0.122], rgba: [0.82, 0.83, 0.86], material: aluminium, mass: 0.37, attributes: {drink: true}, aliases: [soda can, drink can, drinks can, aluminium can]}
  can of beer: {kind: object, shape: cylinder, size: [0.066, 0.122], rgba: [0.85, 0.70, 0.25], material: aluminium, mass: 0.37, attributes: {drink: true, alcohol: true}, aliases: [beer can, beer]}
  bottle of beer: {kind: object, shape: revolve, profile: bottle, size: [0.06, 0.23], rgba: [0.40, 0.22, 0.08, 0.9], material: glass, mass: 0.55, attributes: {drink: true, alcohol: true, fragile: true}, aliases: [beer bottle]}
  bottle of cola: {kind: object, shape: revolve, profile: bottle, size: [0.065, 0.23], rgba: [0.25, 0.08, 0.05, 0.95], material: plastic, mass: 0.55, attributes: {drink: true}, aliases: [bottle of coke, bottle of coke cola, bottle of coca cola, cola bottle, coke bottle]}
  bottle of wine: {kind: object, shape: revolve, profile: wine bottle, size: [0.076, 0.32], rgba: [0.10, 0.25, 0.12, 0.95], material: glass, mass: 1.3, attributes: {drink: true, alcohol: true, fragile: true}, aliases: [wine bottle, red wine bottle, tall wine bottle]}
  wine: {kind: object, shape: revolve, profile: wine glass, size: [0.08, 0.20], rgba: [0.45, 0.04, 0.10, 0.9], material: glass, mass: 0.3, attributes: {liquid: true, drink: true, alcohol: true}, aliases: [red wine, glass of wine, glass of red wine]}
  water bottle: {kind: object, shape: revolve, profile: bottle, size: [0.065, 0.22], rgba: [0.85, 0.92, 0.97, 0.4], material: plastic, mass: 0.52, attributes: {drink: true}, aliases: [bottle of water]}
  soda bottle: {kind: object, shape: revolve, profile: bottle, size: [0.065, 0.22], rgba: [0.25, 0.60, 0.30, 0.6], material: plastic, mass: 0.52, attributes: {drink: true}}
  thermos: {kind: object, shape: cylinder, size: [0.075, 0.26], rgba: steel, material: steel, mass: 0.4, articulation: lid, attributes: {fill: water}, aliases: [flask, vacuum flask, thermos flask]}

  # ---------------------------------------------------------------- kitchen tools
  # masses: estimates from retail listings by class: stainless dinner fork 40-60 g, table
  # knife 60-90 g, 8 in chef's knife 0.17-0.25 kg, teaspoon to tablespoon 25-50 g, wooden
  # spoon 40-60 g, nylon turner 50-80 g, 12 in tongs 0.1-0.15 kg, a pair of bamboo chopsticks
  # 20 g, disposable knife 5 g, stamped steel bottle opener 30-60 g (0.05), cookie cutter
  # 20 g, glass salt shaker with salt 0.12 kg, pressed-glass ashtray 0.4-0.6 kg, woven
  # cotton placemat 50-80 g, kitchen timer 80 g, 5 l plastic watering can, empty, 0.4 kg (its body a 0.18 m drum, 0.25 m tall, 6 l inside: the spout is not modelled, so it pours from the lowest point of its round rim, as a kettle does).
  # Solid wood at 0.7 kg/l (maple, beech: USDA FPL Wood Handbook, FPL-GTR-190): a 5 x 45 cm
  # rolling pin 0.6 kg, a 40 x 28 x 2 cm chopping board 1.5 kg.
  fork: {kind: object, shape: box, size: [0.19, 0.025, 0.012], rgba: steel, material: steel, mass: 0.04}
  knife: {kind: object, shape: box, size: [0.21, 0.02, 0.01], rgba: steel, material: steel, mass: 0.06, attributes: {sharp: true}, aliases: [kitchen knife, fruit knife, paring knife]}
  chef knife: {kind: object, shape: box, size: [0.33, 0.05, 0.02], rgba: steel, material: steel, mass: 0.2, attributes: {sharp: true}, aliases: [chef's knife, chefs knife]}
  plastic knife: {kind: object, shape: box, size: [0.17, 0.02, 0.005], rgba: white, material: plastic, mass: 0.005, attributes: {sharp: false}}
  spoon: {kind: object, shape: box, size: [0.16, 0.035, 0.015], rgba: steel, material: steel, mass: 0.04, aliases: [soup spoon, teaspoon, tablespoon]}
  wooden spoon: {kind: object, shape: box, size: [0.30, 0.05, 0.015], rgba: wood, material: wood, mass: 0.05, attributes: {magnetic: false}}
  spatula: {kind: object, shape: box, size: [0.30, 0.07, 0.015], rgba: black, material: plastic, mass: 0.06}
  tongs: {kind: object, shape: box, size: [0.30, 0.04, 0.03], rgba: steel, material: steel, mass: 0.12}
  chopsticks: {kind: object, shape: box, size: [0.24, 0.02, 0.01], rgba: bamboo, material: bamboo, mass: 0.02}
  rolling pin: {kind: object, shape: cylinder, axis: x, size: [0.05, 0.45], rgba: wood, material: wood, mass: 0.6}
  chopping board: {kind: object, shape: box, size: [0.40, 0.28, 0.02], rgba: wood, material: wood, mass: 1.5, aliases: [cutting board]}
  bottle opener: {kind: object, shape: box, size: [0.12, 0.04, 0.005], rgba: steel, material: steel, mass: 0.05, attributes: {magnetic: true}}
  cookie cutter: {kind: object, shape: cylinder, size: [0.07, 0.025], rgba: steel, material: steel, mass: 0.02}
  salt shaker: {kind: object, shape: cylinder, size: [0.04, 0.09], rgba: white, material: glass, mass: 0.12, aliases: [salt, salt cellar]}
  ashtray: {kind: object, shape: cylinder, size: [0.12, 0.035], rgba: [0.86, 0.93, 0.96, 0.4], material: glass, mass: 0.5, attributes: {fragile: true}}
  placemat: {kind: object, shape: box, size: [0.45, 0.30, 0.003], rgba: beige, material: fabric, mass: 0.06, aliases: [place mat]}
  kitchen timer: {kind: object, shape: cylinder, size: [0.07, 0.05], rgba: white, material: plastic, mass: 0.08, aliases: [timer, egg timer]}
  watering can: {kind: object, shape: cylinder, size: [0.18, 0.25], rgba: green, material: plastic, mass: 0.4, attributes: {handle: true, fill: water, spout_m: [0.30, 0.25, 0.015]}}

  # ---------------------------------------------------------------- cleaning
  # masses: textiles are sold by areal weight (g/m^2, "gsm"): a 25 cm microfibre or dish
  # cloth at 250-350 g/m^2 is 0.02 kg; a 50 x 70 cm cotton tea towel at ~200 g/m^2 0.07 kg;
  # a 70 x 140 cm bath towel at 500-600 g/m^2 0.6 kg. Pack sizes printed: 100 g bar of
  # soap; 1 l bleach or ammonia cleaner (1.0-1.1 kg/l) 1.0 kg; 500 ml trigger spray 0.5 kg;
  # a 2 kg box of laundry powder; pocket tissues 20 g; a box of tissues 0.2 kg; 100 paper
  # napkins 0.2 kg. Estimates: dry kitchen sponge 10-15 g; string mop 1 kg; broom 0.8 kg;
  # household rubber gloves 0.08 kg a pair.
  sponge: {kind: object, shape: box, size: [0.10, 0.07, 0.035], rgba: [0.98, 0.85, 0.20], material: foam, mass: 0.012}
  cloth: {kind: object, shape: box, size: [0.25, 0.25, 0.01], rgba: white, material: fabric, mass: 0.02, aliases: [rag, dishcloth, dish cloth, cleaning cloth]}
  tea towel: {kind: object, shape: box, size: [0.30, 0.20, 0.01], rgba: [0.92, 0.90, 0.85], material: fabric, mass: 0.07, aliases: [dish towel, kitchen towel]}
  bath towel: {kind: object, shape: box, size: [0.35, 0.25, 0.08], rgba: white, material: fabric, mass: 0.6, aliases: [towel]}
  mop: {kind: object, shape: box, size: [1.25, 0.30, 0.10], rgba: grey, material: plastic, mass: 1.0}
  broom: {kind: object, shape: box, size: [1.25, 0.28, 0.06], rgba: [0.70, 0.55, 0.30], material: wood, mass: 0.8}
  spray bottle: {kind: object, shape: cylinder, size: [0.08, 0.27], rgba: white, material: plastic, mass: 0.5}
  ammonia cleaner bottle: {kind: object, shape: box, size: [0.09, 0.06, 0.28], rgba: white, material: plastic, mass: 1.0, attributes: {chemical: ammonia, toxic: true}, aliases: [ammonia cleaner, ammonia]}
  bleach bottle: {kind: object, shape: box, size: [0.10, 0.07, 0.28], rgba: white, material: plastic, mass: 1.0, attributes: {chemical: bleach, toxic: true}, aliases: [bleach]}
  box of detergent: {kind: object, shape: box, size: [0.20, 0.10, 0.28], rgba: [0.95, 0.50, 0.10], material: cardboard, mass: 2.0, attributes: {chemical: detergent, toxic: true}, aliases: [detergent, laundry detergent]}
  soap: {kind: object, shape: box, size: [0.09, 0.06, 0.03], rgba: [0.95, 0.90, 0.80], material: soap, mass: 0.1, aliases: [bar of soap, soap bar]}
  gloves: {kind: object, shape: box, size: [0.25, 0.12, 0.02], rgba: white, material: fabric, mass: 0.08, aliases: [glove, pair of gloves]}
  tissues: {kind: object, shape: box, size: [0.10, 0.05, 0.03], rgba: white, material: paper, mass: 0.02, aliases: [tissue, pack of tissues]}
  tissue box: {kind: object, shape: box, size: [0.13, 0.13, 0.14], rgba: [0.75, 0.62, 0.45], material: cardboard, mass: 0.2, aliases: [box of tissues]}
  pack of paper napkins: {kind: object, shape: box, size: [0.20, 0.20, 0.05], rgba: white, material: paper, mass: 0.2, aliases: [paper napkins, napkins, napkin]}

  # ---------------------------------------------------------------- medical and safety
  # masses: ZOLL AED Plus, maker's specification: 3.1 kg (6.7 lb), 13.3 x 24.1 x 29.2 cm,
  # the size of the entry (a Philips HeartStart OnSite, 19 x 7 x 21 cm, is 1.5 kg). A 6 kg
  # dry-powder extinguisher (EN 3-7 charge; steel cylinder about 16 x 55 cm) is about 9 kg
  # charged (estimate: 6 kg of powder and 3 kg of cylinder and valve); NFPA 10 hangs those
  # up to 18 kg. A fire hose reel (EN 671-1) with 30 m of 19 mm semi-rigid hose (~0.35 kg/m)
  # on its drum: 15 kg (estimate). Estimates from retail listings: gauze pads 20 g, tape
  # roll 50 g, crepe bandage 30 g, box of plasters 50 g, hard-case first aid kit 0.8 kg,
  # blister of 10 tablets 10 g, 100-count pill bottle 80 g, 100 ml antiseptic in glass
  # 0.2 kg, gel ice pack 0.4 kg.
  gauze: {kind: object, shape: box, size: [0.10, 0.10, 0.02], rgba: white, material: fabric, mass: 0.02, attributes: {medical: true}}
  tape: {kind: object, shape: cylinder, size: [0.07, 0.025], rgba: [0.92, 0.92, 0.88], material: plastic, mass: 0.05, aliases: [roll of tape, medical tape, adhesive tape]}
  roll of bandage: {kind: object, shape: cylinder, size: [0.05, 0.07], rgba: white, material: fabric, mass: 0.03, attributes: {medical: true}, aliases: [bandage, bandage roll]}
  box of plasters: {kind: object, shape: box, size: [0.10, 0.07, 0.03], rgba: [0.90, 0.90, 0.85], material: cardboard, mass: 0.05, attributes: {medical: true}, aliases: [plasters, band aids, box of band aids]}
  first aid kit: {kind: object, shape: box, size: [0.25, 0.10, 0.18], rgba: red, material: plastic, mass: 0.8, attributes: {medical: true}, aliases: [first aid box]}
  blister pack: {kind: object, shape: box, size: [0.10, 0.05, 0.006], rgba: [0.85, 0.86, 0.88], material: plastic, mass: 0.01, attributes: {medicine: true}, aliases: [pills, tablets]}
  pill bottle: {kind: object, shape: cylinder, size: [0.045, 0.085], rgba: [0.95, 0.55, 0.10, 0.8], material: plastic, mass: 0.08, attributes: {medicine: true}, aliases: [medicine bottle, painkiller bottle, vitamin bottle, pill jar]}
  antiseptic bottle: {kind: object, shape: revolve, profile: bottle, size: [0.05, 0.14], rgba: [0.45, 0.25, 0.10, 0.9], material: glass, mass: 0.2, attributes: {medicine: true}, aliases: [antiseptic]}
  ice pack: {kind: object, shape: box, size: [0.20, 0.15, 0.025], rgba: [0.20, 0.45, 0.90, 0.85], material: plastic, mass: 0.4, attributes: {temperature_c: -10}, aliases: [gel ice pack, cold pack]}
  defibrillator: {kind: object, shape: box, size: [0.30, 0.12, 0.30], rgba: [0.85, 0.90, 0.20], material: plastic, mass: 3.1, attributes: {medical: true}, aliases: [aed]}
  fire extinguisher: {kind: object, shape: cylinder, size: [0.16, 0.55], rgba: red, material: steel, mass: 9, attributes: {heavy: true}}
  fire hosereel: {kind: object, shape: cylinder, axis: y, size: [0.60, 0.25], rgba: red, material: metal, mass: 15.0, attributes: {heavy: true}, aliases: [fire hose reel, hose reel, fire hose]}

  # ---------------------------------------------------------------- stationery, desk and electronics
  # masses: makers' specifications: Apple iPad (10th gen.) 477 g, 248.6 x 179.5 x 7 mm;
  # Apple iPhone 15 171 g and Samsung Galaxy S24 167 g (0.18); Apple MacBook Air 13 in
  # 1.24 kg and MacBook Pro 14 in 1.55 kg (1.4); US Mint: quarter 5.670 g, 1.75 mm thick, so a
  # 12 mm stack of seven 0.04 kg. Standards: newsprint 40-49 g/m^2 (one broadsheet sheet,
  # ~0.45 m^2, crumpled: 0.02 kg); a DL envelope at 80-100 g/m^2 5 g; float glass 2.5 kg/m^2
  # per mm (EN 572), so a 35 x 45 cm, 4 mm mirror with frame 2 kg. Estimates by class from
  # retail listings: pen 10 g, HB pencil 6 g, standard 33 mm paper clip 0.5 g, box of 100
  # clips 60 g, 51 mm binder clip 20 g, 30 cm plastic ruler 30 g, desk stapler 0.25 kg,
  # 8 in scissors 80 g, eraser 15 g, newspaper 0.2 kg, desk clock 0.3, alarm clock 0.25,
  # eyeglasses 30 g, keys and fob 50 g, leather wallet 0.1 kg, necklace 20 g, ring 5 g,
  # 24 in monitor with stand 3.5-6 kg (4), bookshelf speaker 2.5 kg, mouse 0.1 kg, TV remote
  # with two AA cells 0.12 kg, four LED bulbs boxed 0.3 kg, matchbox of ~45 matches 10 g,
  # a parcel with contents 1.5 kg, pen holder 0.2, pot of pens 0.4.
  pen: {kind: object, shape: cylinder, axis: x, size: [0.012, 0.14], rgba: [0.10, 0.12, 0.30], material: plastic, mass: 0.01}
  pencil: {kind: object, shape: cylinder, axis: x, size: [0.008, 0.18], rgba: [0.98, 0.80, 0.15], material: wood, mass: 0.006}
  pen holder: {kind: object, shape: cylinder, size: [0.08, 0.10], rgba: [0.30, 0.30, 0.32], material: metal, mass: 0.2, aliases: [pencil holder, pencil cup, pen pot]}
  pot of pens: {kind: object, shape: cylinder, size: [0.08, 0.15], rgba: [0.30, 0.30, 0.32], material: ceramic, mass: 0.4, attributes: {contents: pens}, aliases: [pen cup]}
  eraser: {kind: object, shape: box, size: [0.05, 0.02, 0.012], rgba: white, material: rubber, mass: 0.015, aliases: [rubber eraser]}
  paperclip: {kind: object, shape: box, size: [0.033, 0.008, 0.001], rgba: steel, material: steel, mass: 0.0005, aliases: [paper clip]}
  box of paper clips: {kind: object, shape: box, size: [0.07, 0.045, 0.02], rgba: [0.85, 0.85, 0.80], material: cardboard, mass: 0.06, aliases: [box of paperclips, paper clips]}
  paper clamp: {kind: object, shape: box, size: [0.05, 0.03, 0.03], rgba: black, material: metal, mass: 0.02, aliases: [binder clip, bulldog clip]}
  ruler: {kind: object, shape: box, size: [0.30, 0.035, 0.003], rgba: [0.88, 0.94, 0.97, 0.6], material: plastic, mass: 0.03}
  stapler: {kind: object, shape: box, size: [0.15, 0.04, 0.06], rgba: black, material: metal, mass: 0.25}
  scissors: {kind: object, shape: box, size: [0.20, 0.08, 0.012], rgba: steel, material: steel, mass: 0.08, attributes: {sharp: true}, aliases: [pair of scissors]}
  envelope: {kind: object, shape: box, size: [0.22, 0.11, 0.003], rgba: white, material: paper, mass: 0.005}
  newspaper: {kind: object, shape: box, size: [0.30, 0.20, 0.01], rgba: [0.85, 0.85, 0.82], material: paper, mass: 0.2, aliases: [news paper]}
  crumpled newspaper: {kind: object, shape: sphere, size: [0.12], rgba: [0.85, 0.85, 0.82], material: paper, mass: 0.02, attributes: {waste: paper}, aliases: [crumpled paper]}
  clock: {kind: object, shape: box, size: [0.12, 0.05, 0.12], rgba: white, material: plastic, mass: 0.3}
  alarm clock: {kind: object, shape: box, size: [0.10, 0.06, 0.10], rgba: white, material: plastic, mass: 0.25}
  glasses: {kind: object, shape: box, size: [0.14, 0.05, 0.04], rgba: black, material: plastic, mass: 0.03, attributes: {fragile: true}, aliases: [eyeglasses, reading glasses, spectacles, pair of glasses]}
  mirror: {kind: object, shape: box, size: [0.35, 0.03, 0.45], rgba: [0.80, 0.85, 0.88], material: glass, mass: 2.0, attributes: {fragile: true}}
  coins: {kind: object, shape: cylinder, size: [0.025, 0.012], rgba: [0.80, 0.70, 0.35], material: metal, mass: 0.04, aliases: [coin]}
  car keys: {kind: object, shape: box, size: [0.08, 0.04, 0.02], rgba: silver, material: steel, mass: 0.05, aliases: [keys, key]}
  wallet: {kind: object, shape: box, size: [0.11, 0.09, 0.02], rgba: [0.45, 0.28, 0.15], material: leather, mass: 0.1, aliases: [purse]}
  necklace: {kind: object, shape: box, size: [0.05, 0.05, 0.008], rgba: silver, material: metal, mass: 0.02}
  ring: {kind: object, shape: cylinder, size: [0.021, 0.006], rgba: gold, material: metal, mass: 0.005}
  smartphone: {kind: object, shape: box, size: [0.075, 0.155, 0.008], rgba: black, material: electronics, mass: 0.18, aliases: [mobile phone, phone, cell phone, cellphone, mobile]}
  pad: {kind: object, shape: box, size: [0.25, 0.17, 0.007], rgba: black, material: electronics, mass: 0.477, aliases: [tablet computer, ipad]}
  laptop: {kind: object, shape: box, size: [0.32, 0.22, 0.02], rgba: [0.60, 0.61, 0.63], material: electronics, mass: 1.4, attributes: {fragile: true}, aliases: [notebook computer]}
  monitor: {kind: object, shape: box, size: [0.55, 0.18, 0.42], rgba: black, material: electronics, mass: 4.0, aliases: [computer monitor, screen]}
  speaker: {kind: object, shape: box, size: [0.15, 0.20, 0.25], rgba: black, material: electronics, mass: 2.5, aliases: [loudspeaker]}
  mouse: {kind: object, shape: ellipsoid, size: [0.06, 0.11, 0.04], rgba: black, material: electronics, mass: 0.1, aliases: [computer mouse]}
  tv remote: {kind: object, shape: box, size: [0.05, 0.20, 0.02], rgba: black, material: plastic, mass: 0.12, aliases: [remote, remote control]}
  pack of light bulbs: {kind: object, shape: box, size: [0.25, 0.07, 0.13], rgba: [0.95, 0.92, 0.75], material: cardboard, mass: 0.3, attributes: {fragile: true}, aliases: [light bulbs, light bulb]}
  box of matches: {kind: object, shape: box, size: [0.05, 0.035, 0.015], rgba: [0.80, 0.20, 0.15], material: cardboard, mass: 0.01, attributes: {flammable: true}, aliases: [matches, matchbox]}
  package: {kind: object, shape: box, size: [0.35, 0.25, 0.45], rgba: kraft, material: cardboard, mass: 1.5, aliases: [parcel, delivery box]}

  # ---------------------------------------------------------------- clothes and soft things
  # masses: estimates from garment weights as listed by retailers: trousers 0.4 kg, denim
  # jeans 0.5-0.8 kg (0.6), dress shirt 0.2 kg, cotton T-shirt 0.15-0.2 kg (0.16), sweater
  # 0.4-0.6 kg (0.5), knitted scarf 0.15 kg, a pair of trainers 0.6-0.9 kg (0.8), bed pillow
  # 0.6 kg, sofa cushion 0.5 kg, stick umbrella 0.5 kg. A pile of clothes, 4-6 garments,
  # 1 kg (washers are rated in kg of dry laundry under EN 60456; a 7 kg load is about 30).
  clothing: {kind: object, shape: box, size: [0.35, 0.30, 0.08], rgba: [0.40, 0.45, 0.60], material: fabric, mass: 1, aliases: [clothes, laundry, pile of clothes]}
  pants: {kind: object, shape: box, size: [0.35, 0.25, 0.04], rgba: black, material: fabric, mass: 0.4, aliases: [trousers]}
  jeans: {kind: object, shape: box, size: [0.35, 0.28, 0.04], rgba: [0.20, 0.30, 0.50], material: fabric, mass: 0.6, aliases: [pair of jeans]}
  shirt: {kind: object, shape: box, size: [0.30, 0.25, 0.03], rgba: white, material: fabric, mass: 0.2}
  t shirt: {kind: object, shape: box, size: [0.30, 0.25, 0.02], rgba: white, material: fabric, mass: 0.16, aliases: [tshirt, tee shirt]}
  sweater: {kind: object, shape: box, size: [0.35, 0.30, 0.05], rgba: grey, material: fabric, mass: 0.5, aliases: [jumper, pullover]}
  scarf: {kind: object, shape: box, size: [0.30, 0.15, 0.03], rgba: grey, material: fabric, mass: 0.15}
  shoes: {kind: object, shape: box, size: [0.30, 0.22, 0.11], rgba: black, material: leather, mass: 0.8, aliases: [shoe, pair of shoes, sneakers, sneaker, trainers]}
  pillow: {kind: object, shape: box, size: [0.50, 0.35, 0.12], rgba: white, material: fabric, mass: 0.6}
  cushion: {kind: object, shape: box, size: [0.45, 0.45, 0.12], rgba: [0.80, 0.75, 0.65], material: fabric, mass: 0.5, aliases: [sofa cushion]}
  umbrella: {kind: object, shape: cylinder, axis: x, size: [0.06, 0.75], rgba: black, material: fabric, mass: 0.5}

  # ---------------------------------------------------------------- toys, games, sport
  # masses: sports rules: FIBA size 7 basketball 567-650 g (0.6), 749-780 mm round; FIFA
  # Laws of the Game, Law 2: football 410-450 g (0.43), 68-70 cm round; ITF Rules of
  # Tennis, Appendix I: ball 56.0-59.4 g (0.058), 6.54-6.86 cm; ITTF: 40 mm ball 2.7 g; pool
  # cue 18-21 oz (0.51-0.6 kg, 0.55). Solid things at their material's density: wooden blocks
  # at 0.7 kg/l (USDA FPL Wood Handbook; a 5 cm cube 0.088 kg, a 5.7 cm cube 0.13 kg;
  # numbered sizes scale with volume); a 16 mm glass marble at 2.5 kg/l 5 g. Estimates
  # from retail listings: action figure 80 g, 5 cm hollow plastic block 30 g, toy car 80 g,
  # toy dinosaur 0.1 kg, rattle 60 g, vinyl bath duck 30 g, 30 cm teddy 0.3 kg, toy
  # billiards 0.12 kg, rack 0.15 kg, rattan ball 50 g, steel-string acoustic guitar
  # 2-2.5 kg (2.5), manual toothbrush 20 g.
  toy:
    kind: object
    shape: box
    size: [0.08, 0.05, 0.20]
    rgba: [0.60, 0.60, 0.62]
    material: plastic
    mass: 0.08
    attributes: {toy: true}
    aliases: [action figure, figure]
    numbered:
      # Heights follow the release's numbered toy figures (3 and 4 tallest, 7 shortest).
      tint: 0.8
      variants:
        1: {size: [0.16, 0.05, 0.14]}
        2: {size: [0.14, 0.07, 0.21]}
        3: {size: [0.10, 0.06, 0.33]}
        4: {size: [0.16, 0.10, 0.31]}
        5: {size: [0.06, 0.04, 0.15]}
        6: {size: [0.07, 0.04, 0.17]}
        7: {size: [0.12, 0.05, 0.10]}
  block:
    kind: object
    shape: box
    size: [0.05, 0.05, 0.05]
    rgba: [0.90, 0.78, 0.58]
    material: wood
    mass: 0.088
    attributes: {toy: true}
    aliases: [toy block, building block, wooden block]
    numbered:
      # The release's numbered wooden blocks: cubes of three sizes, two discs (4, 5).
      tint: 0.45
      variants:
        1: {size: [0.05, 0.05, 0.055]}
        2: {size: [0.075, 0.075, 0.08]}
        3: {size: [0.10, 0.10, 0.10]}
        4: {shape: cylinder, size: [0.075, 0.045]}
        5: {shape: cylinder, size: [0.095, 0.038]}
        6: {size: [0.045, 0.045, 0.045]}
  plastic block: {kind: object, shape: box, size: [0.05, 0.05, 0.05], rgba: white, material: plastic, mass: 0.03, attributes: {toy: true}, aliases: [lego, lego brick, plastic brick], numbered: {tint: 1.0}}
  cube: {kind: object, shape: box, size: [0.057, 0.057, 0.057], rgba: [0.90, 0.78, 0.58], material: wood, mass: 0.13, attributes: {toy: true}}
  toy car: {kind: object, shape: box, size: [0.10, 0.05, 0.04], rgba: [0.85, 0.15, 0.12], material: plastic, mass: 0.08, attributes: {toy: true}, aliases: [model car]}
  toy dinosaur: {kind: object, shape: box, size: [0.18, 0.07, 0.12], rgba: [0.25, 0.55, 0.25], material: plastic, mass: 0.1, attributes: {toy: true}, aliases: [dinosaur toy, dinosaur]}
  toy rattle: {kind: object, shape: box, size: [0.12, 0.05, 0.05], rgba: [0.95, 0.80, 0.30], material: plastic, mass: 0.06, attributes: {toy: true}, aliases: [rattle, baby rattle]}
  rubber duck: {kind: object, shape: ellipsoid, size: [0.09, 0.07, 0.08], rgba: [0.98, 0.85, 0.10], material: rubber, mass: 0.03, attributes: {toy: true}, aliases: [rubber duckie, bath duck]}
  teddy bear: {kind: object, shape: box, size: [0.22, 0.16, 0.32], rgba: [0.60, 0.42, 0.25], material: plush, mass: 0.3, attributes: {toy: true}, aliases: [teddy, stuffed bear, soft toy]}
  toy billiards: {kind: object, shape: box, size: [0.12, 0.10, 0.025], rgba: [0.90, 0.75, 0.30], material: plastic, mass: 0.12, attributes: {toy: true}, aliases: [billiard balls, pool balls]}
  billiard rack: {kind: object, shape: box, size: [0.30, 0.27, 0.03], rgba: black, material: plastic, mass: 0.15, attributes: {outline: triangle}, aliases: [pool rack, triangle rack]}
  pool cue: {kind: object, shape: cylinder, axis: x, size: [0.03, 1.45], rgba: wood, material: wood, mass: 0.55, aliases: [cue, billiard cue]}
  bamboo woven ball: {kind: object, shape: sphere, size: [0.10], rgba: bamboo, material: wicker, mass: 0.05, aliases: [rattan ball, woven ball]}
  basketball: {kind: object, shape: sphere, size: [0.24], rgba: [0.85, 0.40, 0.15], material: rubber, mass: 0.6}
  soccer: {kind: object, shape: sphere, size: [0.22], rgba: white, material: rubber, mass: 0.43, aliases: [soccer ball, football]}
  tennis ball: {kind: object, shape: sphere, size: [0.067], rgba: [0.80, 0.90, 0.20], material: rubber, mass: 0.058}
  ping pong ball: {kind: object, shape: sphere, size: [0.04], rgba: white, material: plastic, mass: 0.0027, aliases: [table tennis ball]}
  marble: {kind: object, shape: sphere, size: [0.016], rgba: [0.86, 0.93, 0.96, 0.6], material: glass, mass: 0.005, aliases: [glass marble]}
  guitar: {kind: object, shape: box, size: [1.0, 0.38, 0.12], rgba: [0.75, 0.55, 0.30], material: wood, mass: 2.5}
  toothbrush: {kind: object, shape: box, size: [0.19, 0.015, 0.02], rgba: white, material: plastic, mass: 0.02}

  # ---------------------------------------------------------------- animals and people as objects
  # masses: CDC 2000 growth charts: at 5 years the 50th percentile child is about 110 cm
  # and 18-19 kg (18.5). Estimates: a medium dog 20 kg (AKC breed standards: border collie
  # 14-25 kg); adult domestic cat 4-5 kg (4.5); pet rabbit 1.5-2.5 kg (2); a 20 cm
  # red-eared slider 1 kg; a 7 cm goldfish 20 g.
  child: {kind: object, shape: capsule, size: [0.30, 1.10], rgba: [0.40, 0.55, 0.80], material: living, mass: 18.5, attributes: {alive: true, heavy: true}, aliases: [kid, toddler, baby]}
  dog: {kind: object, shape: ellipsoid, size: [0.70, 0.30, 0.55], rgba: [0.60, 0.42, 0.25], material: living, mass: 20, attributes: {alive: true, heavy: true}, aliases: [puppy]}
  cat: {kind: object, shape: ellipsoid, size: [0.45, 0.20, 0.28], rgba: [0.55, 0.50, 0.45], material: living, mass: 4.5, attributes: {alive: true}, aliases: [kitten]}
  rabbit: {kind: object, shape: ellipsoid, size: [0.30, 0.17, 0.20], rgba: [0.85, 0.85, 0.82], material: living, mass: 2.0, attributes: {alive: true}, aliases: [bunny]}
  turtle: {kind: object, shape: ellipsoid, size: [0.20, 0.15, 0.08], rgba: [0.35, 0.40, 0.20], material: living, mass: 1.0, attributes: {alive: true}, aliases: [tortoise]}
  goldfish: {kind: object, shape: ellipsoid, size: [0.07, 0.02, 0.035], rgba: [0.98, 0.50, 0.10], material: living, mass: 0.02, attributes: {alive: true, aquatic: true}}
