// wumpsim.h: the simulator's version and move limit under the original's macro names.
#ifndef WUMPSIM_H
#define WUMPSIM_H

#define WUMPSIM_VERSION "3.2"
#define MAX_MOVES_PER_GAME 1000

#endif  // WUMPSIM_H
