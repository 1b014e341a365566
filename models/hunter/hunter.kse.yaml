# Annotations of the model 'hunter' (hunter.live): a Wumpus World hunter that really plays.
# The decisions are here (which branch of Act, in which order, under which condition): take the
# gold, bring it home, explore what is proven safe, shoot when that opens a square, step onto an
# unproven square when its expected score beats climbing out, else give up. The reasoning (map,
# pit and wumpus inference, the chance of death, safe paths, shots, the expected score of a risk)
# is the user C++ class hunter::HunterKnowledge (hunter_knowledge.h), which the blackboard holds
# as `knowledge`: the guards call its const queries, the activities of hunter_play.cc its commands.
# Expressions are event[condition]/action; empty = unguarded.
framework: wumpus

# The model's own C++ type: its header (beside this file) is included by hunter_behavior.h.
types:
  HunterKnowledge:
    cpp: hunter::HunterKnowledge
    header: hunter_knowledge.h
    doc: what the percepts prove about the cave, and the moves planned from it
    methods:
      GlitterHere: "bool () const"
      HasGold: "bool () const"
      HasArrow: "bool () const"
      AtHome: "bool () const"
      WumpusDead: "bool () const"
      WumpusLocated: "bool () const"
      GoldLocated: "bool () const"
      GoldWithinReach: "bool () const"
      SafeUnvisitedReachable: "bool () const"
      ShotWorthIt: "bool () const"
      RiskWorthIt: "bool () const"
      WorldSize: "int () const"
      StartTry: "void ()"
      Update: "void (Percept)"

variables:
  knowledge: {type: HunterKnowledge, doc: "the cave as far as the percepts prove it (new per world, kept across tries)"}
  climbed: {type: bool, init: false, doc: "the last move was CLIMB: at (1,1) it ends the try"}

events:

transitions:
  "start -> init": ""
  "init -> Hunt~": "/climbed = false"
  "Hunt~ -> end": ""
  "start -> sense": ""
  "sense -> Act": ""
  "Act -> end": ""
  "start -> choice": ""
  # The policy, first match wins (guarded branches in model order; giveUp is the else).
  "choice -> grab": "[knowledge.GlitterHere() && !knowledge.HasGold()]"
  "choice -> climb": "[knowledge.HasGold() && knowledge.AtHome()]"
  "choice -> goHome": "[knowledge.HasGold()]"
  "choice -> fetchGold": "[knowledge.GoldWithinReach()]"
  "choice -> explore": "[knowledge.SafeUnvisitedReachable()]"
  "choice -> shoot": "[knowledge.ShotWorthIt()]"
  # Nothing safe is left and no shot helps: step onto the unproven square whose expected score
  # (death at -1000 with its exact chance, the play after it in the caves the percepts allow)
  # beats walking home now.
  "choice -> takeRisk": "[knowledge.RiskWorthIt()]"
  # Nothing is worth trying: walk home without the gold and climb out.
  "choice -> giveUp": ""
  "giveUp -> end": ""
  "takeRisk -> end": ""
  "shoot -> end": ""
  "explore -> end": ""
  "fetchGold -> end": ""
  "goHome -> end": ""
  "climb -> end": ""
  "grab -> end": ""
  # One move per step while in the cave: take in the percept, then act.
  "start -> Hunt": ""
  "Hunt -> Hunt": "[!climbed]"

# Every activity is user code in hunter_play.cc (the knowledge must see each move it makes).
activities:
  init: {call: "hunter::play::Init", header: "hunter_play.h"}
  sense: {call: "hunter::play::Sense", header: "hunter_play.h"}
  grab: {call: "hunter::play::Grab", header: "hunter_play.h"}
  climb: {call: "hunter::play::Climb", header: "hunter_play.h"}
  goHome: {call: "hunter::play::MoveHome", header: "hunter_play.h"}
  fetchGold: {call: "hunter::play::FetchGold", header: "hunter_play.h"}
  explore: {call: "hunter::play::Explore", header: "hunter_play.h"}
  shoot: {call: "hunter::play::Shoot", header: "hunter_play.h"}
  takeRisk: {call: "hunter::play::TakeRisk", header: "hunter_play.h"}
  giveUp: {call: "hunter::play::MoveHome", header: "hunter_play.h"}
