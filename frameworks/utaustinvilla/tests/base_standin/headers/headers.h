// Stand-in for the base code's headers/headers.h: the play modes, sides, skills and kick types the profile uses.
#pragma once

#define PM_BEFORE_KICK_OFF 0
#define PM_KICK_OFF_LEFT 1
#define PM_KICK_OFF_RIGHT 2
#define PM_PLAY_ON 3
#define PM_GOAL_LEFT 6
#define PM_GOAL_RIGHT 7
#define PM_GAME_OVER 8

#define SIDE_LEFT 0
#define SIDE_RIGHT 1

enum SkillType {
  SKILL_WALK_OMNI,
  SKILL_STAND,
  SKILL_KICK_LEFT_LEG,
  SKILL_KICK_RIGHT_LEG,
  SKILL_KICK_IK_0_LEFT_LEG,
  SKILL_KICK_IK_0_RIGHT_LEG,
  SKILL_NONE
};

#define KICK_NONE -1
#define KICK_DRIBBLE 0
#define KICK_FORWARD 1
#define KICK_IK 2

#define NUM_AGENTS 11
