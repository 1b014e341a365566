# An economy bot for StarCraft (issue 8): three regions run side by side, one step per game frame.
# - gatherIdleWorkers~: whenever a worker stands idle, send it to work again.
# - Produce~: every 8 frames (a 336 ms game-time timer), train a worker while below targetWorkers,
#   unless minerals must be saved for a supply depot that is needed and not yet ordered.
# - Supply~: every 8 frames, order a supply depot when free plus pending supply falls to supplyMargin.
framework: starcraft

variables:
  targetWorkers: {type: int, init: 40, doc: "train workers until we have this many"}
  supplyMargin: {type: int, init: 4, doc: "order a depot when free plus pending supply is this low"}

events:

transitions:
  "start -> gatherIdleWorkers~||Produce~||Supply~": ""
  "gatherIdleWorkers~||Produce~||Supply~ -> end": ""
  "start -> gatherIdleWorkers~": ""
  "gatherIdleWorkers~ -> end": ""
  "start -> Produce~": ""
  "Produce~ -> end": ""
  "start -> Supply~": ""
  "Supply~ -> end": ""
  "start -> gatherIdleWorkers": ""
  "gatherIdleWorkers -> gatherIdleWorkers": "[idleWorkers() > 0]"
  "Produce/start -> choice": ""
  "choice -> trainWorker": "[workers() + workersInTraining() < targetWorkers && !(supplyLeft() + pendingSupply() <= supplyMargin && pendingSupply() == 0 && minerals() < 150)]"
  "choice -> skipTrain": ""
  "skipTrain -> end": ""
  "trainWorker -> end": ""
  "start -> Produce": "/TimeoutAction.produce.336"
  "Produce -> Produce": "[TimeoutCheck(produce)]/TimeoutAction.produce.336"
  "Supply/start -> choice": ""
  "choice -> buildSupply": "[supplyTotal() < 200 && supplyLeft() + pendingSupply() <= supplyMargin && minerals() >= 100]"
  "choice -> skipSupply": ""
  "skipSupply -> end": ""
  "buildSupply -> end": ""
  "start -> Supply": "/TimeoutAction.supply.336"
  "Supply -> Supply": "[TimeoutCheck(supply)]/TimeoutAction.supply.336"

activities:
  gatherIdleWorkers: gatherIdleWorkers
  trainWorker: trainWorker
  skipTrain: idle
  buildSupply: buildSupply
  skipSupply: idle
