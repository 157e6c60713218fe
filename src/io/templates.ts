/** What "New" starts from: the smallest file the game loads, drawn with the demo's images. */
export const NEW_TEMPLATE = `# A new character. Part images are found at SPRITESHEET + lower-case part name + EXTENSION;
# this template borrows the demo's images so there is something to see. Point SPRITESHEET at yours.
SPRITESHEET=demo/kit/kit_
EXTENSION=.tga
# The frame is (24 + 32) x (40 + 16) pixels; ORIGINX is the column of the feet.
CONFIG=SIZE 24,40;ORIGINX 28
BODYPARTS=HEAD 6,13;\\
          TORSO 4,9;\\
          LEG_FRONT 2,0;\\
          LEG_BACK 2,0
# Joints from the origin, y up. The first listed is drawn on top.
SKELETON_STAND=HEAD 0,17;\\
               TORSO 0,7;\\
               LEG_FRONT 1,7;\\
               LEG_BACK -1,7
ANIM_IDLE=DELAY 0.5;ROW 1;SKELETON SKELETON_STAND
ANIM_IDLE_1=
ANIM_IDLE_2=HEAD 0,-1
# The game plays ANIM_RUN while the player walks (without it, it crashes) and ANIM_IDLE standing.
ANIM_RUN=DELAY 0.15;ROW 2;SKELETON SKELETON_STAND
ANIM_RUN_1=LEG_FRONT 1,0;LEG_BACK -1,0
ANIM_RUN_2=LEG_FRONT -1,0;LEG_BACK 1,0
`;
