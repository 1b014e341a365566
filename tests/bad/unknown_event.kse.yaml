# model: wumpie
events: [bump]
transitions:
  "choice -> turnRight": "bumpp"
  "choice -> turnLeft": "/raise turned"
  "choice -> forward": "inform(a, b)"
