# W2 ring of 1000 states (written by bench/gen_ring.sh): S_i --next--> S_(i+1 mod N).
framework: console
events:
  - next
transitions:
  "w2_1000/start -> Loop": ""
  "Loop -> Loop": ""
  "Loop/start -> S0": ""
  "S0 -> S1": "next"
  "S1 -> S2": "next"
  "S2 -> S3": "next"
  "S3 -> S4": "next"
  "S4 -> S5": "next"
  "S5 -> S6": "next"
  "S6 -> S7": "next"
  "S7 -> S8": "next"
  "S8 -> S9": "next"
  "S9 -> S10": "next"
  "S10 -> S11": "next"
  "S11 -> S12": "next"
  "S12 -> S13": "next"
  "S13 -> S14": "next"
  "S14 -> S15": "next"
  "S15 -> S16": "next"
  "S16 -> S17": "next"
  "S17 -> S18": "next"
  "S18 -> S19": "next"
  "S19 -> S20": "next"
  "S20 -> S21": "next"
  "S21 -> S22": "next"
  "S22 -> S23": "next"
  "S23 -> S24": "next"
  "S24 -> S25": "next"
  "S25 -> S26": "next"
  "S26 -> S27": "next"
  "S27 -> S28": "next"
  "S28 -> S29": "next"
  "S29 -> S30": "next"
  "S30 -> S31": "next"
  "S31 -> S32": "next"
  "S32 -> S33": "next"
  "S33 -> S34": "next"
  "S34 -> S35": "next"
  "S35 -> S36": "next"
  "S36 -> S37": "next"
  "S37 -> S38": "next"
  "S38 -> S39": "next"
  "S39 -> S40": "next"
  "S40 -> S41": "next"
  "S41 -> S42": "next"
  "S42 -> S43": "next"
  "S43 -> S44": "next"
  "S44 -> S45": "next"
  "S45 -> S46": "next"
  "S46 -> S47": "next"
  "S47 -> S48": "next"
  "S48 -> S49": "next"
  "S49 -> S50": "next"
  "S50 -> S51": "next"
  "S51 -> S52": "next"
  "S52 -> S53": "next"
  "S53 -> S54": "next"
  "S54 -> S55": "next"
  "S55 -> S56": "next"
  "S56 -> S57": "next"
  "S57 -> S58": "next"
  "S58 -> S59": "next"
  "S59 -> S60": "next"
  "S60 -> S61": "next"
  "S61 -> S62": "next"
  "S62 -> S63": "next"
  "S63 -> S64": "next"
  "S64 -> S65": "next"
  "S65 -> S66": "next"
  "S66 -> S67": "next"
  "S67 -> S68": "next"
  "S68 -> S69": "next"
  "S69 -> S70": "next"
  "S70 -> S71": "next"
  "S71 -> S72": "next"
  "S72 -> S73": "next"
  "S73 -> S74": "next"
  "S74 -> S75": "next"
  "S75 -> S76": "next"
  "S76 -> S77": "next"
  "S77 -> S78": "next"
  "S78 -> S79": "next"
  "S79 -> S80": "next"
  "S80 -> S81": "next"
  "S81 -> S82": "next"
  "S82 -> S83": "next"
  "S83 -> S84": "next"
  "S84 -> S85": "next"
  "S85 -> S86": "next"
  "S86 -> S87": "next"
  "S87 -> S88": "next"
  "S88 -> S89": "next"
  "S89 -> S90": "next"
  "S90 -> S91": "next"
  "S91 -> S92": "next"
  "S92 -> S93": "next"
  "S93 -> S94": "next"
  "S94 -> S95": "next"
  "S95 -> S96": "next"
  "S96 -> S97": "next"
  "S97 -> S98": "next"
  "S98 -> S99": "next"
  "S99 -> S100": "next"
  "S100 -> S101": "next"
  "S101 -> S102": "next"
  "S102 -> S103": "next"
  "S103 -> S104": "next"
  "S104 -> S105": "next"
  "S105 -> S106": "next"
  "S106 -> S107": "next"
  "S107 -> S108": "next"
  "S108 -> S109": "next"
  "S109 -> S110": "next"
  "S110 -> S111": "next"
  "S111 -> S112": "next"
  "S112 -> S113": "next"
  "S113 -> S114": "next"
  "S114 -> S115": "next"
  "S115 -> S116": "next"
  "S116 -> S117": "next"
  "S117 -> S118": "next"
  "S118 -> S119": "next"
  "S119 -> S120": "next"
  "S120 -> S121": "next"
  "S121 -> S122": "next"
  "S122 -> S123": "next"
  "S123 -> S124": "next"
  "S124 -> S125": "next"
  "S125 -> S126": "next"
  "S126 -> S127": "next"
  "S127 -> S128": "next"
  "S128 -> S129": "next"
  "S129 -> S130": "next"
  "S130 -> S131": "next"
  "S131 -> S132": "next"
  "S132 -> S133": "next"
  "S133 -> S134": "next"
  "S134 -> S135": "next"
  "S135 -> S136": "next"
  "S136 -> S137": "next"
  "S137 -> S138": "next"
  "S138 -> S139": "next"
  "S139 -> S140": "next"
  "S140 -> S141": "next"
  "S141 -> S142": "next"
  "S142 -> S143": "next"
  "S143 -> S144": "next"
  "S144 -> S145": "next"
  "S145 -> S146": "next"
  "S146 -> S147": "next"
  "S147 -> S148": "next"
  "S148 -> S149": "next"
  "S149 -> S150": "next"
  "S150 -> S151": "next"
  "S151 -> S152": "next"
  "S152 -> S153": "next"
  "S153 -> S154": "next"
  "S154 -> S155": "next"
  "S155 -> S156": "next"
  "S156 -> S157": "next"
  "S157 -> S158": "next"
  "S158 -> S159": "next"
  "S159 -> S160": "next"
  "S160 -> S161": "next"
  "S161 -> S162": "next"
  "S162 -> S163": "next"
  "S163 -> S164": "next"
  "S164 -> S165": "next"
  "S165 -> S166": "next"
  "S166 -> S167": "next"
  "S167 -> S168": "next"
  "S168 -> S169": "next"
  "S169 -> S170": "next"
  "S170 -> S171": "next"
  "S171 -> S172": "next"
  "S172 -> S173": "next"
  "S173 -> S174": "next"
  "S174 -> S175": "next"
  "S175 -> S176": "next"
  "S176 -> S177": "next"
  "S177 -> S178": "next"
  "S178 -> S179": "next"
  "S179 -> S180": "next"
  "S180 -> S181": "next"
  "S181 -> S182": "next"
  "S182 -> S183": "next"
  "S183 -> S184": "next"
  "S184 -> S185": "next"
  "S185 -> S186": "next"
  "S186 -> S187": "next"
  "S187 -> S188": "next"
  "S188 -> S189": "next"
  "S189 -> S190": "next"
  "S190 -> S191": "next"
  "S191 -> S192": "next"
  "S192 -> S193": "next"
  "S193 -> S194": "next"
  "S194 -> S195": "next"
  "S195 -> S196": "next"
  "S196 -> S197": "next"
  "S197 -> S198": "next"
  "S198 -> S199": "next"
  "S199 -> S200": "next"
  "S200 -> S201": "next"
  "S201 -> S202": "next"
  "S202 -> S203": "next"
  "S203 -> S204": "next"
  "S204 -> S205": "next"
  "S205 -> S206": "next"
  "S206 -> S207": "next"
  "S207 -> S208": "next"
  "S208 -> S209": "next"
  "S209 -> S210": "next"
  "S210 -> S211": "next"
  "S211 -> S212": "next"
  "S212 -> S213": "next"
  "S213 -> S214": "next"
  "S214 -> S215": "next"
  "S215 -> S216": "next"
  "S216 -> S217": "next"
  "S217 -> S218": "next"
  "S218 -> S219": "next"
  "S219 -> S220": "next"
  "S220 -> S221": "next"
  "S221 -> S222": "next"
  "S222 -> S223": "next"
  "S223 -> S224": "next"
  "S224 -> S225": "next"
  "S225 -> S226": "next"
  "S226 -> S227": "next"
  "S227 -> S228": "next"
  "S228 -> S229": "next"
  "S229 -> S230": "next"
  "S230 -> S231": "next"
  "S231 -> S232": "next"
  "S232 -> S233": "next"
  "S233 -> S234": "next"
  "S234 -> S235": "next"
  "S235 -> S236": "next"
  "S236 -> S237": "next"
  "S237 -> S238": "next"
  "S238 -> S239": "next"
  "S239 -> S240": "next"
  "S240 -> S241": "next"
  "S241 -> S242": "next"
  "S242 -> S243": "next"
  "S243 -> S244": "next"
  "S244 -> S245": "next"
  "S245 -> S246": "next"
  "S246 -> S247": "next"
  "S247 -> S248": "next"
  "S248 -> S249": "next"
  "S249 -> S250": "next"
  "S250 -> S251": "next"
  "S251 -> S252": "next"
  "S252 -> S253": "next"
  "S253 -> S254": "next"
  "S254 -> S255": "next"
  "S255 -> S256": "next"
  "S256 -> S257": "next"
  "S257 -> S258": "next"
  "S258 -> S259": "next"
  "S259 -> S260": "next"
  "S260 -> S261": "next"
  "S261 -> S262": "next"
  "S262 -> S263": "next"
  "S263 -> S264": "next"
  "S264 -> S265": "next"
  "S265 -> S266": "next"
  "S266 -> S267": "next"
  "S267 -> S268": "next"
  "S268 -> S269": "next"
  "S269 -> S270": "next"
  "S270 -> S271": "next"
  "S271 -> S272": "next"
  "S272 -> S273": "next"
  "S273 -> S274": "next"
  "S274 -> S275": "next"
  "S275 -> S276": "next"
  "S276 -> S277": "next"
  "S277 -> S278": "next"
  "S278 -> S279": "next"
  "S279 -> S280": "next"
  "S280 -> S281": "next"
  "S281 -> S282": "next"
  "S282 -> S283": "next"
  "S283 -> S284": "next"
  "S284 -> S285": "next"
  "S285 -> S286": "next"
  "S286 -> S287": "next"
  "S287 -> S288": "next"
  "S288 -> S289": "next"
  "S289 -> S290": "next"
  "S290 -> S291": "next"
  "S291 -> S292": "next"
  "S292 -> S293": "next"
  "S293 -> S294": "next"
  "S294 -> S295": "next"
  "S295 -> S296": "next"
  "S296 -> S297": "next"
  "S297 -> S298": "next"
  "S298 -> S299": "next"
  "S299 -> S300": "next"
  "S300 -> S301": "next"
  "S301 -> S302": "next"
  "S302 -> S303": "next"
  "S303 -> S304": "next"
  "S304 -> S305": "next"
  "S305 -> S306": "next"
  "S306 -> S307": "next"
  "S307 -> S308": "next"
  "S308 -> S309": "next"
  "S309 -> S310": "next"
  "S310 -> S311": "next"
  "S311 -> S312": "next"
  "S312 -> S313": "next"
  "S313 -> S314": "next"
  "S314 -> S315": "next"
  "S315 -> S316": "next"
  "S316 -> S317": "next"
  "S317 -> S318": "next"
  "S318 -> S319": "next"
  "S319 -> S320": "next"
  "S320 -> S321": "next"
  "S321 -> S322": "next"
  "S322 -> S323": "next"
  "S323 -> S324": "next"
  "S324 -> S325": "next"
  "S325 -> S326": "next"
  "S326 -> S327": "next"
  "S327 -> S328": "next"
  "S328 -> S329": "next"
  "S329 -> S330": "next"
  "S330 -> S331": "next"
  "S331 -> S332": "next"
  "S332 -> S333": "next"
  "S333 -> S334": "next"
  "S334 -> S335": "next"
  "S335 -> S336": "next"
  "S336 -> S337": "next"
  "S337 -> S338": "next"
  "S338 -> S339": "next"
  "S339 -> S340": "next"
  "S340 -> S341": "next"
  "S341 -> S342": "next"
  "S342 -> S343": "next"
  "S343 -> S344": "next"
  "S344 -> S345": "next"
  "S345 -> S346": "next"
  "S346 -> S347": "next"
  "S347 -> S348": "next"
  "S348 -> S349": "next"
  "S349 -> S350": "next"
  "S350 -> S351": "next"
  "S351 -> S352": "next"
  "S352 -> S353": "next"
  "S353 -> S354": "next"
  "S354 -> S355": "next"
  "S355 -> S356": "next"
  "S356 -> S357": "next"
  "S357 -> S358": "next"
  "S358 -> S359": "next"
  "S359 -> S360": "next"
  "S360 -> S361": "next"
  "S361 -> S362": "next"
  "S362 -> S363": "next"
  "S363 -> S364": "next"
  "S364 -> S365": "next"
  "S365 -> S366": "next"
  "S366 -> S367": "next"
  "S367 -> S368": "next"
  "S368 -> S369": "next"
  "S369 -> S370": "next"
  "S370 -> S371": "next"
  "S371 -> S372": "next"
  "S372 -> S373": "next"
  "S373 -> S374": "next"
  "S374 -> S375": "next"
  "S375 -> S376": "next"
  "S376 -> S377": "next"
  "S377 -> S378": "next"
  "S378 -> S379": "next"
  "S379 -> S380": "next"
  "S380 -> S381": "next"
  "S381 -> S382": "next"
  "S382 -> S383": "next"
  "S383 -> S384": "next"
  "S384 -> S385": "next"
  "S385 -> S386": "next"
  "S386 -> S387": "next"
  "S387 -> S388": "next"
  "S388 -> S389": "next"
  "S389 -> S390": "next"
  "S390 -> S391": "next"
  "S391 -> S392": "next"
  "S392 -> S393": "next"
  "S393 -> S394": "next"
  "S394 -> S395": "next"
  "S395 -> S396": "next"
  "S396 -> S397": "next"
  "S397 -> S398": "next"
  "S398 -> S399": "next"
  "S399 -> S400": "next"
  "S400 -> S401": "next"
  "S401 -> S402": "next"
  "S402 -> S403": "next"
  "S403 -> S404": "next"
  "S404 -> S405": "next"
  "S405 -> S406": "next"
  "S406 -> S407": "next"
  "S407 -> S408": "next"
  "S408 -> S409": "next"
  "S409 -> S410": "next"
  "S410 -> S411": "next"
  "S411 -> S412": "next"
  "S412 -> S413": "next"
  "S413 -> S414": "next"
  "S414 -> S415": "next"
  "S415 -> S416": "next"
  "S416 -> S417": "next"
  "S417 -> S418": "next"
  "S418 -> S419": "next"
  "S419 -> S420": "next"
  "S420 -> S421": "next"
  "S421 -> S422": "next"
  "S422 -> S423": "next"
  "S423 -> S424": "next"
  "S424 -> S425": "next"
  "S425 -> S426": "next"
  "S426 -> S427": "next"
  "S427 -> S428": "next"
  "S428 -> S429": "next"
  "S429 -> S430": "next"
  "S430 -> S431": "next"
  "S431 -> S432": "next"
  "S432 -> S433": "next"
  "S433 -> S434": "next"
  "S434 -> S435": "next"
  "S435 -> S436": "next"
  "S436 -> S437": "next"
  "S437 -> S438": "next"
  "S438 -> S439": "next"
  "S439 -> S440": "next"
  "S440 -> S441": "next"
  "S441 -> S442": "next"
  "S442 -> S443": "next"
  "S443 -> S444": "next"
  "S444 -> S445": "next"
  "S445 -> S446": "next"
  "S446 -> S447": "next"
  "S447 -> S448": "next"
  "S448 -> S449": "next"
  "S449 -> S450": "next"
  "S450 -> S451": "next"
  "S451 -> S452": "next"
  "S452 -> S453": "next"
  "S453 -> S454": "next"
  "S454 -> S455": "next"
  "S455 -> S456": "next"
  "S456 -> S457": "next"
  "S457 -> S458": "next"
  "S458 -> S459": "next"
  "S459 -> S460": "next"
  "S460 -> S461": "next"
  "S461 -> S462": "next"
  "S462 -> S463": "next"
  "S463 -> S464": "next"
  "S464 -> S465": "next"
  "S465 -> S466": "next"
  "S466 -> S467": "next"
  "S467 -> S468": "next"
  "S468 -> S469": "next"
  "S469 -> S470": "next"
  "S470 -> S471": "next"
  "S471 -> S472": "next"
  "S472 -> S473": "next"
  "S473 -> S474": "next"
  "S474 -> S475": "next"
  "S475 -> S476": "next"
  "S476 -> S477": "next"
  "S477 -> S478": "next"
  "S478 -> S479": "next"
  "S479 -> S480": "next"
  "S480 -> S481": "next"
  "S481 -> S482": "next"
  "S482 -> S483": "next"
  "S483 -> S484": "next"
  "S484 -> S485": "next"
  "S485 -> S486": "next"
  "S486 -> S487": "next"
  "S487 -> S488": "next"
  "S488 -> S489": "next"
  "S489 -> S490": "next"
  "S490 -> S491": "next"
  "S491 -> S492": "next"
  "S492 -> S493": "next"
  "S493 -> S494": "next"
  "S494 -> S495": "next"
  "S495 -> S496": "next"
  "S496 -> S497": "next"
  "S497 -> S498": "next"
  "S498 -> S499": "next"
  "S499 -> S500": "next"
  "S500 -> S501": "next"
  "S501 -> S502": "next"
  "S502 -> S503": "next"
  "S503 -> S504": "next"
  "S504 -> S505": "next"
  "S505 -> S506": "next"
  "S506 -> S507": "next"
  "S507 -> S508": "next"
  "S508 -> S509": "next"
  "S509 -> S510": "next"
  "S510 -> S511": "next"
  "S511 -> S512": "next"
  "S512 -> S513": "next"
  "S513 -> S514": "next"
  "S514 -> S515": "next"
  "S515 -> S516": "next"
  "S516 -> S517": "next"
  "S517 -> S518": "next"
  "S518 -> S519": "next"
  "S519 -> S520": "next"
  "S520 -> S521": "next"
  "S521 -> S522": "next"
  "S522 -> S523": "next"
  "S523 -> S524": "next"
  "S524 -> S525": "next"
  "S525 -> S526": "next"
  "S526 -> S527": "next"
  "S527 -> S528": "next"
  "S528 -> S529": "next"
  "S529 -> S530": "next"
  "S530 -> S531": "next"
  "S531 -> S532": "next"
  "S532 -> S533": "next"
  "S533 -> S534": "next"
  "S534 -> S535": "next"
  "S535 -> S536": "next"
  "S536 -> S537": "next"
  "S537 -> S538": "next"
  "S538 -> S539": "next"
  "S539 -> S540": "next"
  "S540 -> S541": "next"
  "S541 -> S542": "next"
  "S542 -> S543": "next"
  "S543 -> S544": "next"
  "S544 -> S545": "next"
  "S545 -> S546": "next"
  "S546 -> S547": "next"
  "S547 -> S548": "next"
  "S548 -> S549": "next"
  "S549 -> S550": "next"
  "S550 -> S551": "next"
  "S551 -> S552": "next"
  "S552 -> S553": "next"
  "S553 -> S554": "next"
  "S554 -> S555": "next"
  "S555 -> S556": "next"
  "S556 -> S557": "next"
  "S557 -> S558": "next"
  "S558 -> S559": "next"
  "S559 -> S560": "next"
  "S560 -> S561": "next"
  "S561 -> S562": "next"
  "S562 -> S563": "next"
  "S563 -> S564": "next"
  "S564 -> S565": "next"
  "S565 -> S566": "next"
  "S566 -> S567": "next"
  "S567 -> S568": "next"
  "S568 -> S569": "next"
  "S569 -> S570": "next"
  "S570 -> S571": "next"
  "S571 -> S572": "next"
  "S572 -> S573": "next"
  "S573 -> S574": "next"
  "S574 -> S575": "next"
  "S575 -> S576": "next"
  "S576 -> S577": "next"
  "S577 -> S578": "next"
  "S578 -> S579": "next"
  "S579 -> S580": "next"
  "S580 -> S581": "next"
  "S581 -> S582": "next"
  "S582 -> S583": "next"
  "S583 -> S584": "next"
  "S584 -> S585": "next"
  "S585 -> S586": "next"
  "S586 -> S587": "next"
  "S587 -> S588": "next"
  "S588 -> S589": "next"
  "S589 -> S590": "next"
  "S590 -> S591": "next"
  "S591 -> S592": "next"
  "S592 -> S593": "next"
  "S593 -> S594": "next"
  "S594 -> S595": "next"
  "S595 -> S596": "next"
  "S596 -> S597": "next"
  "S597 -> S598": "next"
  "S598 -> S599": "next"
  "S599 -> S600": "next"
  "S600 -> S601": "next"
  "S601 -> S602": "next"
  "S602 -> S603": "next"
  "S603 -> S604": "next"
  "S604 -> S605": "next"
  "S605 -> S606": "next"
  "S606 -> S607": "next"
  "S607 -> S608": "next"
  "S608 -> S609": "next"
  "S609 -> S610": "next"
  "S610 -> S611": "next"
  "S611 -> S612": "next"
  "S612 -> S613": "next"
  "S613 -> S614": "next"
  "S614 -> S615": "next"
  "S615 -> S616": "next"
  "S616 -> S617": "next"
  "S617 -> S618": "next"
  "S618 -> S619": "next"
  "S619 -> S620": "next"
  "S620 -> S621": "next"
  "S621 -> S622": "next"
  "S622 -> S623": "next"
  "S623 -> S624": "next"
  "S624 -> S625": "next"
  "S625 -> S626": "next"
  "S626 -> S627": "next"
  "S627 -> S628": "next"
  "S628 -> S629": "next"
  "S629 -> S630": "next"
  "S630 -> S631": "next"
  "S631 -> S632": "next"
  "S632 -> S633": "next"
  "S633 -> S634": "next"
  "S634 -> S635": "next"
  "S635 -> S636": "next"
  "S636 -> S637": "next"
  "S637 -> S638": "next"
  "S638 -> S639": "next"
  "S639 -> S640": "next"
  "S640 -> S641": "next"
  "S641 -> S642": "next"
  "S642 -> S643": "next"
  "S643 -> S644": "next"
  "S644 -> S645": "next"
  "S645 -> S646": "next"
  "S646 -> S647": "next"
  "S647 -> S648": "next"
  "S648 -> S649": "next"
  "S649 -> S650": "next"
  "S650 -> S651": "next"
  "S651 -> S652": "next"
  "S652 -> S653": "next"
  "S653 -> S654": "next"
  "S654 -> S655": "next"
  "S655 -> S656": "next"
  "S656 -> S657": "next"
  "S657 -> S658": "next"
  "S658 -> S659": "next"
  "S659 -> S660": "next"
  "S660 -> S661": "next"
  "S661 -> S662": "next"
  "S662 -> S663": "next"
  "S663 -> S664": "next"
  "S664 -> S665": "next"
  "S665 -> S666": "next"
  "S666 -> S667": "next"
  "S667 -> S668": "next"
  "S668 -> S669": "next"
  "S669 -> S670": "next"
  "S670 -> S671": "next"
  "S671 -> S672": "next"
  "S672 -> S673": "next"
  "S673 -> S674": "next"
  "S674 -> S675": "next"
  "S675 -> S676": "next"
  "S676 -> S677": "next"
  "S677 -> S678": "next"
  "S678 -> S679": "next"
  "S679 -> S680": "next"
  "S680 -> S681": "next"
  "S681 -> S682": "next"
  "S682 -> S683": "next"
  "S683 -> S684": "next"
  "S684 -> S685": "next"
  "S685 -> S686": "next"
  "S686 -> S687": "next"
  "S687 -> S688": "next"
  "S688 -> S689": "next"
  "S689 -> S690": "next"
  "S690 -> S691": "next"
  "S691 -> S692": "next"
  "S692 -> S693": "next"
  "S693 -> S694": "next"
  "S694 -> S695": "next"
  "S695 -> S696": "next"
  "S696 -> S697": "next"
  "S697 -> S698": "next"
  "S698 -> S699": "next"
  "S699 -> S700": "next"
  "S700 -> S701": "next"
  "S701 -> S702": "next"
  "S702 -> S703": "next"
  "S703 -> S704": "next"
  "S704 -> S705": "next"
  "S705 -> S706": "next"
  "S706 -> S707": "next"
  "S707 -> S708": "next"
  "S708 -> S709": "next"
  "S709 -> S710": "next"
  "S710 -> S711": "next"
  "S711 -> S712": "next"
  "S712 -> S713": "next"
  "S713 -> S714": "next"
  "S714 -> S715": "next"
  "S715 -> S716": "next"
  "S716 -> S717": "next"
  "S717 -> S718": "next"
  "S718 -> S719": "next"
  "S719 -> S720": "next"
  "S720 -> S721": "next"
  "S721 -> S722": "next"
  "S722 -> S723": "next"
  "S723 -> S724": "next"
  "S724 -> S725": "next"
  "S725 -> S726": "next"
  "S726 -> S727": "next"
  "S727 -> S728": "next"
  "S728 -> S729": "next"
  "S729 -> S730": "next"
  "S730 -> S731": "next"
  "S731 -> S732": "next"
  "S732 -> S733": "next"
  "S733 -> S734": "next"
  "S734 -> S735": "next"
  "S735 -> S736": "next"
  "S736 -> S737": "next"
  "S737 -> S738": "next"
  "S738 -> S739": "next"
  "S739 -> S740": "next"
  "S740 -> S741": "next"
  "S741 -> S742": "next"
  "S742 -> S743": "next"
  "S743 -> S744": "next"
  "S744 -> S745": "next"
  "S745 -> S746": "next"
  "S746 -> S747": "next"
  "S747 -> S748": "next"
  "S748 -> S749": "next"
  "S749 -> S750": "next"
  "S750 -> S751": "next"
  "S751 -> S752": "next"
  "S752 -> S753": "next"
  "S753 -> S754": "next"
  "S754 -> S755": "next"
  "S755 -> S756": "next"
  "S756 -> S757": "next"
  "S757 -> S758": "next"
  "S758 -> S759": "next"
  "S759 -> S760": "next"
  "S760 -> S761": "next"
  "S761 -> S762": "next"
  "S762 -> S763": "next"
  "S763 -> S764": "next"
  "S764 -> S765": "next"
  "S765 -> S766": "next"
  "S766 -> S767": "next"
  "S767 -> S768": "next"
  "S768 -> S769": "next"
  "S769 -> S770": "next"
  "S770 -> S771": "next"
  "S771 -> S772": "next"
  "S772 -> S773": "next"
  "S773 -> S774": "next"
  "S774 -> S775": "next"
  "S775 -> S776": "next"
  "S776 -> S777": "next"
  "S777 -> S778": "next"
  "S778 -> S779": "next"
  "S779 -> S780": "next"
  "S780 -> S781": "next"
  "S781 -> S782": "next"
  "S782 -> S783": "next"
  "S783 -> S784": "next"
  "S784 -> S785": "next"
  "S785 -> S786": "next"
  "S786 -> S787": "next"
  "S787 -> S788": "next"
  "S788 -> S789": "next"
  "S789 -> S790": "next"
  "S790 -> S791": "next"
  "S791 -> S792": "next"
  "S792 -> S793": "next"
  "S793 -> S794": "next"
  "S794 -> S795": "next"
  "S795 -> S796": "next"
  "S796 -> S797": "next"
  "S797 -> S798": "next"
  "S798 -> S799": "next"
  "S799 -> S800": "next"
  "S800 -> S801": "next"
  "S801 -> S802": "next"
  "S802 -> S803": "next"
  "S803 -> S804": "next"
  "S804 -> S805": "next"
  "S805 -> S806": "next"
  "S806 -> S807": "next"
  "S807 -> S808": "next"
  "S808 -> S809": "next"
  "S809 -> S810": "next"
  "S810 -> S811": "next"
  "S811 -> S812": "next"
  "S812 -> S813": "next"
  "S813 -> S814": "next"
  "S814 -> S815": "next"
  "S815 -> S816": "next"
  "S816 -> S817": "next"
  "S817 -> S818": "next"
  "S818 -> S819": "next"
  "S819 -> S820": "next"
  "S820 -> S821": "next"
  "S821 -> S822": "next"
  "S822 -> S823": "next"
  "S823 -> S824": "next"
  "S824 -> S825": "next"
  "S825 -> S826": "next"
  "S826 -> S827": "next"
  "S827 -> S828": "next"
  "S828 -> S829": "next"
  "S829 -> S830": "next"
  "S830 -> S831": "next"
  "S831 -> S832": "next"
  "S832 -> S833": "next"
  "S833 -> S834": "next"
  "S834 -> S835": "next"
  "S835 -> S836": "next"
  "S836 -> S837": "next"
  "S837 -> S838": "next"
  "S838 -> S839": "next"
  "S839 -> S840": "next"
  "S840 -> S841": "next"
  "S841 -> S842": "next"
  "S842 -> S843": "next"
  "S843 -> S844": "next"
  "S844 -> S845": "next"
  "S845 -> S846": "next"
  "S846 -> S847": "next"
  "S847 -> S848": "next"
  "S848 -> S849": "next"
  "S849 -> S850": "next"
  "S850 -> S851": "next"
  "S851 -> S852": "next"
  "S852 -> S853": "next"
  "S853 -> S854": "next"
  "S854 -> S855": "next"
  "S855 -> S856": "next"
  "S856 -> S857": "next"
  "S857 -> S858": "next"
  "S858 -> S859": "next"
  "S859 -> S860": "next"
  "S860 -> S861": "next"
  "S861 -> S862": "next"
  "S862 -> S863": "next"
  "S863 -> S864": "next"
  "S864 -> S865": "next"
  "S865 -> S866": "next"
  "S866 -> S867": "next"
  "S867 -> S868": "next"
  "S868 -> S869": "next"
  "S869 -> S870": "next"
  "S870 -> S871": "next"
  "S871 -> S872": "next"
  "S872 -> S873": "next"
  "S873 -> S874": "next"
  "S874 -> S875": "next"
  "S875 -> S876": "next"
  "S876 -> S877": "next"
  "S877 -> S878": "next"
  "S878 -> S879": "next"
  "S879 -> S880": "next"
  "S880 -> S881": "next"
  "S881 -> S882": "next"
  "S882 -> S883": "next"
  "S883 -> S884": "next"
  "S884 -> S885": "next"
  "S885 -> S886": "next"
  "S886 -> S887": "next"
  "S887 -> S888": "next"
  "S888 -> S889": "next"
  "S889 -> S890": "next"
  "S890 -> S891": "next"
  "S891 -> S892": "next"
  "S892 -> S893": "next"
  "S893 -> S894": "next"
  "S894 -> S895": "next"
  "S895 -> S896": "next"
  "S896 -> S897": "next"
  "S897 -> S898": "next"
  "S898 -> S899": "next"
  "S899 -> S900": "next"
  "S900 -> S901": "next"
  "S901 -> S902": "next"
  "S902 -> S903": "next"
  "S903 -> S904": "next"
  "S904 -> S905": "next"
  "S905 -> S906": "next"
  "S906 -> S907": "next"
  "S907 -> S908": "next"
  "S908 -> S909": "next"
  "S909 -> S910": "next"
  "S910 -> S911": "next"
  "S911 -> S912": "next"
  "S912 -> S913": "next"
  "S913 -> S914": "next"
  "S914 -> S915": "next"
  "S915 -> S916": "next"
  "S916 -> S917": "next"
  "S917 -> S918": "next"
  "S918 -> S919": "next"
  "S919 -> S920": "next"
  "S920 -> S921": "next"
  "S921 -> S922": "next"
  "S922 -> S923": "next"
  "S923 -> S924": "next"
  "S924 -> S925": "next"
  "S925 -> S926": "next"
  "S926 -> S927": "next"
  "S927 -> S928": "next"
  "S928 -> S929": "next"
  "S929 -> S930": "next"
  "S930 -> S931": "next"
  "S931 -> S932": "next"
  "S932 -> S933": "next"
  "S933 -> S934": "next"
  "S934 -> S935": "next"
  "S935 -> S936": "next"
  "S936 -> S937": "next"
  "S937 -> S938": "next"
  "S938 -> S939": "next"
  "S939 -> S940": "next"
  "S940 -> S941": "next"
  "S941 -> S942": "next"
  "S942 -> S943": "next"
  "S943 -> S944": "next"
  "S944 -> S945": "next"
  "S945 -> S946": "next"
  "S946 -> S947": "next"
  "S947 -> S948": "next"
  "S948 -> S949": "next"
  "S949 -> S950": "next"
  "S950 -> S951": "next"
  "S951 -> S952": "next"
  "S952 -> S953": "next"
  "S953 -> S954": "next"
  "S954 -> S955": "next"
  "S955 -> S956": "next"
  "S956 -> S957": "next"
  "S957 -> S958": "next"
  "S958 -> S959": "next"
  "S959 -> S960": "next"
  "S960 -> S961": "next"
  "S961 -> S962": "next"
  "S962 -> S963": "next"
  "S963 -> S964": "next"
  "S964 -> S965": "next"
  "S965 -> S966": "next"
  "S966 -> S967": "next"
  "S967 -> S968": "next"
  "S968 -> S969": "next"
  "S969 -> S970": "next"
  "S970 -> S971": "next"
  "S971 -> S972": "next"
  "S972 -> S973": "next"
  "S973 -> S974": "next"
  "S974 -> S975": "next"
  "S975 -> S976": "next"
  "S976 -> S977": "next"
  "S977 -> S978": "next"
  "S978 -> S979": "next"
  "S979 -> S980": "next"
  "S980 -> S981": "next"
  "S981 -> S982": "next"
  "S982 -> S983": "next"
  "S983 -> S984": "next"
  "S984 -> S985": "next"
  "S985 -> S986": "next"
  "S986 -> S987": "next"
  "S987 -> S988": "next"
  "S988 -> S989": "next"
  "S989 -> S990": "next"
  "S990 -> S991": "next"
  "S991 -> S992": "next"
  "S992 -> S993": "next"
  "S993 -> S994": "next"
  "S994 -> S995": "next"
  "S995 -> S996": "next"
  "S996 -> S997": "next"
  "S997 -> S998": "next"
  "S998 -> S999": "next"
  "S999 -> end": "next"
activities:
  S0: {call: "bench::Nothing", header: "bench_nothing.h"}
  S1: {call: "bench::Nothing", header: "bench_nothing.h"}
  S2: {call: "bench::Nothing", header: "bench_nothing.h"}
  S3: {call: "bench::Nothing", header: "bench_nothing.h"}
  S4: {call: "bench::Nothing", header: "bench_nothing.h"}
  S5: {call: "bench::Nothing", header: "bench_nothing.h"}
  S6: {call: "bench::Nothing", header: "bench_nothing.h"}
  S7: {call: "bench::Nothing", header: "bench_nothing.h"}
  S8: {call: "bench::Nothing", header: "bench_nothing.h"}
  S9: {call: "bench::Nothing", header: "bench_nothing.h"}
  S10: {call: "bench::Nothing", header: "bench_nothing.h"}
  S11: {call: "bench::Nothing", header: "bench_nothing.h"}
  S12: {call: "bench::Nothing", header: "bench_nothing.h"}
  S13: {call: "bench::Nothing", header: "bench_nothing.h"}
  S14: {call: "bench::Nothing", header: "bench_nothing.h"}
  S15: {call: "bench::Nothing", header: "bench_nothing.h"}
  S16: {call: "bench::Nothing", header: "bench_nothing.h"}
  S17: {call: "bench::Nothing", header: "bench_nothing.h"}
  S18: {call: "bench::Nothing", header: "bench_nothing.h"}
  S19: {call: "bench::Nothing", header: "bench_nothing.h"}
  S20: {call: "bench::Nothing", header: "bench_nothing.h"}
  S21: {call: "bench::Nothing", header: "bench_nothing.h"}
  S22: {call: "bench::Nothing", header: "bench_nothing.h"}
  S23: {call: "bench::Nothing", header: "bench_nothing.h"}
  S24: {call: "bench::Nothing", header: "bench_nothing.h"}
  S25: {call: "bench::Nothing", header: "bench_nothing.h"}
  S26: {call: "bench::Nothing", header: "bench_nothing.h"}
  S27: {call: "bench::Nothing", header: "bench_nothing.h"}
  S28: {call: "bench::Nothing", header: "bench_nothing.h"}
  S29: {call: "bench::Nothing", header: "bench_nothing.h"}
  S30: {call: "bench::Nothing", header: "bench_nothing.h"}
  S31: {call: "bench::Nothing", header: "bench_nothing.h"}
  S32: {call: "bench::Nothing", header: "bench_nothing.h"}
  S33: {call: "bench::Nothing", header: "bench_nothing.h"}
  S34: {call: "bench::Nothing", header: "bench_nothing.h"}
  S35: {call: "bench::Nothing", header: "bench_nothing.h"}
  S36: {call: "bench::Nothing", header: "bench_nothing.h"}
  S37: {call: "bench::Nothing", header: "bench_nothing.h"}
  S38: {call: "bench::Nothing", header: "bench_nothing.h"}
  S39: {call: "bench::Nothing", header: "bench_nothing.h"}
  S40: {call: "bench::Nothing", header: "bench_nothing.h"}
  S41: {call: "bench::Nothing", header: "bench_nothing.h"}
  S42: {call: "bench::Nothing", header: "bench_nothing.h"}
  S43: {call: "bench::Nothing", header: "bench_nothing.h"}
  S44: {call: "bench::Nothing", header: "bench_nothing.h"}
  S45: {call: "bench::Nothing", header: "bench_nothing.h"}
  S46: {call: "bench::Nothing", header: "bench_nothing.h"}
  S47: {call: "bench::Nothing", header: "bench_nothing.h"}
  S48: {call: "bench::Nothing", header: "bench_nothing.h"}
  S49: {call: "bench::Nothing", header: "bench_nothing.h"}
  S50: {call: "bench::Nothing", header: "bench_nothing.h"}
  S51: {call: "bench::Nothing", header: "bench_nothing.h"}
  S52: {call: "bench::Nothing", header: "bench_nothing.h"}
  S53: {call: "bench::Nothing", header: "bench_nothing.h"}
  S54: {call: "bench::Nothing", header: "bench_nothing.h"}
  S55: {call: "bench::Nothing", header: "bench_nothing.h"}
  S56: {call: "bench::Nothing", header: "bench_nothing.h"}
  S57: {call: "bench::Nothing", header: "bench_nothing.h"}
  S58: {call: "bench::Nothing", header: "bench_nothing.h"}
  S59: {call: "bench::Nothing", header: "bench_nothing.h"}
  S60: {call: "bench::Nothing", header: "bench_nothing.h"}
  S61: {call: "bench::Nothing", header: "bench_nothing.h"}
  S62: {call: "bench::Nothing", header: "bench_nothing.h"}
  S63: {call: "bench::Nothing", header: "bench_nothing.h"}
  S64: {call: "bench::Nothing", header: "bench_nothing.h"}
  S65: {call: "bench::Nothing", header: "bench_nothing.h"}
  S66: {call: "bench::Nothing", header: "bench_nothing.h"}
  S67: {call: "bench::Nothing", header: "bench_nothing.h"}
  S68: {call: "bench::Nothing", header: "bench_nothing.h"}
  S69: {call: "bench::Nothing", header: "bench_nothing.h"}
  S70: {call: "bench::Nothing", header: "bench_nothing.h"}
  S71: {call: "bench::Nothing", header: "bench_nothing.h"}
  S72: {call: "bench::Nothing", header: "bench_nothing.h"}
  S73: {call: "bench::Nothing", header: "bench_nothing.h"}
  S74: {call: "bench::Nothing", header: "bench_nothing.h"}
  S75: {call: "bench::Nothing", header: "bench_nothing.h"}
  S76: {call: "bench::Nothing", header: "bench_nothing.h"}
  S77: {call: "bench::Nothing", header: "bench_nothing.h"}
  S78: {call: "bench::Nothing", header: "bench_nothing.h"}
  S79: {call: "bench::Nothing", header: "bench_nothing.h"}
  S80: {call: "bench::Nothing", header: "bench_nothing.h"}
  S81: {call: "bench::Nothing", header: "bench_nothing.h"}
  S82: {call: "bench::Nothing", header: "bench_nothing.h"}
  S83: {call: "bench::Nothing", header: "bench_nothing.h"}
  S84: {call: "bench::Nothing", header: "bench_nothing.h"}
  S85: {call: "bench::Nothing", header: "bench_nothing.h"}
  S86: {call: "bench::Nothing", header: "bench_nothing.h"}
  S87: {call: "bench::Nothing", header: "bench_nothing.h"}
  S88: {call: "bench::Nothing", header: "bench_nothing.h"}
  S89: {call: "bench::Nothing", header: "bench_nothing.h"}
  S90: {call: "bench::Nothing", header: "bench_nothing.h"}
  S91: {call: "bench::Nothing", header: "bench_nothing.h"}
  S92: {call: "bench::Nothing", header: "bench_nothing.h"}
  S93: {call: "bench::Nothing", header: "bench_nothing.h"}
  S94: {call: "bench::Nothing", header: "bench_nothing.h"}
  S95: {call: "bench::Nothing", header: "bench_nothing.h"}
  S96: {call: "bench::Nothing", header: "bench_nothing.h"}
  S97: {call: "bench::Nothing", header: "bench_nothing.h"}
  S98: {call: "bench::Nothing", header: "bench_nothing.h"}
  S99: {call: "bench::Nothing", header: "bench_nothing.h"}
  S100: {call: "bench::Nothing", header: "bench_nothing.h"}
  S101: {call: "bench::Nothing", header: "bench_nothing.h"}
  S102: {call: "bench::Nothing", header: "bench_nothing.h"}
  S103: {call: "bench::Nothing", header: "bench_nothing.h"}
  S104: {call: "bench::Nothing", header: "bench_nothing.h"}
  S105: {call: "bench::Nothing", header: "bench_nothing.h"}
  S106: {call: "bench::Nothing", header: "bench_nothing.h"}
  S107: {call: "bench::Nothing", header: "bench_nothing.h"}
  S108: {call: "bench::Nothing", header: "bench_nothing.h"}
  S109: {call: "bench::Nothing", header: "bench_nothing.h"}
  S110: {call: "bench::Nothing", header: "bench_nothing.h"}
  S111: {call: "bench::Nothing", header: "bench_nothing.h"}
  S112: {call: "bench::Nothing", header: "bench_nothing.h"}
  S113: {call: "bench::Nothing", header: "bench_nothing.h"}
  S114: {call: "bench::Nothing", header: "bench_nothing.h"}
  S115: {call: "bench::Nothing", header: "bench_nothing.h"}
  S116: {call: "bench::Nothing", header: "bench_nothing.h"}
  S117: {call: "bench::Nothing", header: "bench_nothing.h"}
  S118: {call: "bench::Nothing", header: "bench_nothing.h"}
  S119: {call: "bench::Nothing", header: "bench_nothing.h"}
  S120: {call: "bench::Nothing", header: "bench_nothing.h"}
  S121: {call: "bench::Nothing", header: "bench_nothing.h"}
  S122: {call: "bench::Nothing", header: "bench_nothing.h"}
  S123: {call: "bench::Nothing", header: "bench_nothing.h"}
  S124: {call: "bench::Nothing", header: "bench_nothing.h"}
  S125: {call: "bench::Nothing", header: "bench_nothing.h"}
  S126: {call: "bench::Nothing", header: "bench_nothing.h"}
  S127: {call: "bench::Nothing", header: "bench_nothing.h"}
  S128: {call: "bench::Nothing", header: "bench_nothing.h"}
  S129: {call: "bench::Nothing", header: "bench_nothing.h"}
  S130: {call: "bench::Nothing", header: "bench_nothing.h"}
  S131: {call: "bench::Nothing", header: "bench_nothing.h"}
  S132: {call: "bench::Nothing", header: "bench_nothing.h"}
  S133: {call: "bench::Nothing", header: "bench_nothing.h"}
  S134: {call: "bench::Nothing", header: "bench_nothing.h"}
  S135: {call: "bench::Nothing", header: "bench_nothing.h"}
  S136: {call: "bench::Nothing", header: "bench_nothing.h"}
  S137: {call: "bench::Nothing", header: "bench_nothing.h"}
  S138: {call: "bench::Nothing", header: "bench_nothing.h"}
  S139: {call: "bench::Nothing", header: "bench_nothing.h"}
  S140: {call: "bench::Nothing", header: "bench_nothing.h"}
  S141: {call: "bench::Nothing", header: "bench_nothing.h"}
  S142: {call: "bench::Nothing", header: "bench_nothing.h"}
  S143: {call: "bench::Nothing", header: "bench_nothing.h"}
  S144: {call: "bench::Nothing", header: "bench_nothing.h"}
  S145: {call: "bench::Nothing", header: "bench_nothing.h"}
  S146: {call: "bench::Nothing", header: "bench_nothing.h"}
  S147: {call: "bench::Nothing", header: "bench_nothing.h"}
  S148: {call: "bench::Nothing", header: "bench_nothing.h"}
  S149: {call: "bench::Nothing", header: "bench_nothing.h"}
  S150: {call: "bench::Nothing", header: "bench_nothing.h"}
  S151: {call: "bench::Nothing", header: "bench_nothing.h"}
  S152: {call: "bench::Nothing", header: "bench_nothing.h"}
  S153: {call: "bench::Nothing", header: "bench_nothing.h"}
  S154: {call: "bench::Nothing", header: "bench_nothing.h"}
  S155: {call: "bench::Nothing", header: "bench_nothing.h"}
  S156: {call: "bench::Nothing", header: "bench_nothing.h"}
  S157: {call: "bench::Nothing", header: "bench_nothing.h"}
  S158: {call: "bench::Nothing", header: "bench_nothing.h"}
  S159: {call: "bench::Nothing", header: "bench_nothing.h"}
  S160: {call: "bench::Nothing", header: "bench_nothing.h"}
  S161: {call: "bench::Nothing", header: "bench_nothing.h"}
  S162: {call: "bench::Nothing", header: "bench_nothing.h"}
  S163: {call: "bench::Nothing", header: "bench_nothing.h"}
  S164: {call: "bench::Nothing", header: "bench_nothing.h"}
  S165: {call: "bench::Nothing", header: "bench_nothing.h"}
  S166: {call: "bench::Nothing", header: "bench_nothing.h"}
  S167: {call: "bench::Nothing", header: "bench_nothing.h"}
  S168: {call: "bench::Nothing", header: "bench_nothing.h"}
  S169: {call: "bench::Nothing", header: "bench_nothing.h"}
  S170: {call: "bench::Nothing", header: "bench_nothing.h"}
  S171: {call: "bench::Nothing", header: "bench_nothing.h"}
  S172: {call: "bench::Nothing", header: "bench_nothing.h"}
  S173: {call: "bench::Nothing", header: "bench_nothing.h"}
  S174: {call: "bench::Nothing", header: "bench_nothing.h"}
  S175: {call: "bench::Nothing", header: "bench_nothing.h"}
  S176: {call: "bench::Nothing", header: "bench_nothing.h"}
  S177: {call: "bench::Nothing", header: "bench_nothing.h"}
  S178: {call: "bench::Nothing", header: "bench_nothing.h"}
  S179: {call: "bench::Nothing", header: "bench_nothing.h"}
  S180: {call: "bench::Nothing", header: "bench_nothing.h"}
  S181: {call: "bench::Nothing", header: "bench_nothing.h"}
  S182: {call: "bench::Nothing", header: "bench_nothing.h"}
  S183: {call: "bench::Nothing", header: "bench_nothing.h"}
  S184: {call: "bench::Nothing", header: "bench_nothing.h"}
  S185: {call: "bench::Nothing", header: "bench_nothing.h"}
  S186: {call: "bench::Nothing", header: "bench_nothing.h"}
  S187: {call: "bench::Nothing", header: "bench_nothing.h"}
  S188: {call: "bench::Nothing", header: "bench_nothing.h"}
  S189: {call: "bench::Nothing", header: "bench_nothing.h"}
  S190: {call: "bench::Nothing", header: "bench_nothing.h"}
  S191: {call: "bench::Nothing", header: "bench_nothing.h"}
  S192: {call: "bench::Nothing", header: "bench_nothing.h"}
  S193: {call: "bench::Nothing", header: "bench_nothing.h"}
  S194: {call: "bench::Nothing", header: "bench_nothing.h"}
  S195: {call: "bench::Nothing", header: "bench_nothing.h"}
  S196: {call: "bench::Nothing", header: "bench_nothing.h"}
  S197: {call: "bench::Nothing", header: "bench_nothing.h"}
  S198: {call: "bench::Nothing", header: "bench_nothing.h"}
  S199: {call: "bench::Nothing", header: "bench_nothing.h"}
  S200: {call: "bench::Nothing", header: "bench_nothing.h"}
  S201: {call: "bench::Nothing", header: "bench_nothing.h"}
  S202: {call: "bench::Nothing", header: "bench_nothing.h"}
  S203: {call: "bench::Nothing", header: "bench_nothing.h"}
  S204: {call: "bench::Nothing", header: "bench_nothing.h"}
  S205: {call: "bench::Nothing", header: "bench_nothing.h"}
  S206: {call: "bench::Nothing", header: "bench_nothing.h"}
  S207: {call: "bench::Nothing", header: "bench_nothing.h"}
  S208: {call: "bench::Nothing", header: "bench_nothing.h"}
  S209: {call: "bench::Nothing", header: "bench_nothing.h"}
  S210: {call: "bench::Nothing", header: "bench_nothing.h"}
  S211: {call: "bench::Nothing", header: "bench_nothing.h"}
  S212: {call: "bench::Nothing", header: "bench_nothing.h"}
  S213: {call: "bench::Nothing", header: "bench_nothing.h"}
  S214: {call: "bench::Nothing", header: "bench_nothing.h"}
  S215: {call: "bench::Nothing", header: "bench_nothing.h"}
  S216: {call: "bench::Nothing", header: "bench_nothing.h"}
  S217: {call: "bench::Nothing", header: "bench_nothing.h"}
  S218: {call: "bench::Nothing", header: "bench_nothing.h"}
  S219: {call: "bench::Nothing", header: "bench_nothing.h"}
  S220: {call: "bench::Nothing", header: "bench_nothing.h"}
  S221: {call: "bench::Nothing", header: "bench_nothing.h"}
  S222: {call: "bench::Nothing", header: "bench_nothing.h"}
  S223: {call: "bench::Nothing", header: "bench_nothing.h"}
  S224: {call: "bench::Nothing", header: "bench_nothing.h"}
  S225: {call: "bench::Nothing", header: "bench_nothing.h"}
  S226: {call: "bench::Nothing", header: "bench_nothing.h"}
  S227: {call: "bench::Nothing", header: "bench_nothing.h"}
  S228: {call: "bench::Nothing", header: "bench_nothing.h"}
  S229: {call: "bench::Nothing", header: "bench_nothing.h"}
  S230: {call: "bench::Nothing", header: "bench_nothing.h"}
  S231: {call: "bench::Nothing", header: "bench_nothing.h"}
  S232: {call: "bench::Nothing", header: "bench_nothing.h"}
  S233: {call: "bench::Nothing", header: "bench_nothing.h"}
  S234: {call: "bench::Nothing", header: "bench_nothing.h"}
  S235: {call: "bench::Nothing", header: "bench_nothing.h"}
  S236: {call: "bench::Nothing", header: "bench_nothing.h"}
  S237: {call: "bench::Nothing", header: "bench_nothing.h"}
  S238: {call: "bench::Nothing", header: "bench_nothing.h"}
  S239: {call: "bench::Nothing", header: "bench_nothing.h"}
  S240: {call: "bench::Nothing", header: "bench_nothing.h"}
  S241: {call: "bench::Nothing", header: "bench_nothing.h"}
  S242: {call: "bench::Nothing", header: "bench_nothing.h"}
  S243: {call: "bench::Nothing", header: "bench_nothing.h"}
  S244: {call: "bench::Nothing", header: "bench_nothing.h"}
  S245: {call: "bench::Nothing", header: "bench_nothing.h"}
  S246: {call: "bench::Nothing", header: "bench_nothing.h"}
  S247: {call: "bench::Nothing", header: "bench_nothing.h"}
  S248: {call: "bench::Nothing", header: "bench_nothing.h"}
  S249: {call: "bench::Nothing", header: "bench_nothing.h"}
  S250: {call: "bench::Nothing", header: "bench_nothing.h"}
  S251: {call: "bench::Nothing", header: "bench_nothing.h"}
  S252: {call: "bench::Nothing", header: "bench_nothing.h"}
  S253: {call: "bench::Nothing", header: "bench_nothing.h"}
  S254: {call: "bench::Nothing", header: "bench_nothing.h"}
  S255: {call: "bench::Nothing", header: "bench_nothing.h"}
  S256: {call: "bench::Nothing", header: "bench_nothing.h"}
  S257: {call: "bench::Nothing", header: "bench_nothing.h"}
  S258: {call: "bench::Nothing", header: "bench_nothing.h"}
  S259: {call: "bench::Nothing", header: "bench_nothing.h"}
  S260: {call: "bench::Nothing", header: "bench_nothing.h"}
  S261: {call: "bench::Nothing", header: "bench_nothing.h"}
  S262: {call: "bench::Nothing", header: "bench_nothing.h"}
  S263: {call: "bench::Nothing", header: "bench_nothing.h"}
  S264: {call: "bench::Nothing", header: "bench_nothing.h"}
  S265: {call: "bench::Nothing", header: "bench_nothing.h"}
  S266: {call: "bench::Nothing", header: "bench_nothing.h"}
  S267: {call: "bench::Nothing", header: "bench_nothing.h"}
  S268: {call: "bench::Nothing", header: "bench_nothing.h"}
  S269: {call: "bench::Nothing", header: "bench_nothing.h"}
  S270: {call: "bench::Nothing", header: "bench_nothing.h"}
  S271: {call: "bench::Nothing", header: "bench_nothing.h"}
  S272: {call: "bench::Nothing", header: "bench_nothing.h"}
  S273: {call: "bench::Nothing", header: "bench_nothing.h"}
  S274: {call: "bench::Nothing", header: "bench_nothing.h"}
  S275: {call: "bench::Nothing", header: "bench_nothing.h"}
  S276: {call: "bench::Nothing", header: "bench_nothing.h"}
  S277: {call: "bench::Nothing", header: "bench_nothing.h"}
  S278: {call: "bench::Nothing", header: "bench_nothing.h"}
  S279: {call: "bench::Nothing", header: "bench_nothing.h"}
  S280: {call: "bench::Nothing", header: "bench_nothing.h"}
  S281: {call: "bench::Nothing", header: "bench_nothing.h"}
  S282: {call: "bench::Nothing", header: "bench_nothing.h"}
  S283: {call: "bench::Nothing", header: "bench_nothing.h"}
  S284: {call: "bench::Nothing", header: "bench_nothing.h"}
  S285: {call: "bench::Nothing", header: "bench_nothing.h"}
  S286: {call: "bench::Nothing", header: "bench_nothing.h"}
  S287: {call: "bench::Nothing", header: "bench_nothing.h"}
  S288: {call: "bench::Nothing", header: "bench_nothing.h"}
  S289: {call: "bench::Nothing", header: "bench_nothing.h"}
  S290: {call: "bench::Nothing", header: "bench_nothing.h"}
  S291: {call: "bench::Nothing", header: "bench_nothing.h"}
  S292: {call: "bench::Nothing", header: "bench_nothing.h"}
  S293: {call: "bench::Nothing", header: "bench_nothing.h"}
  S294: {call: "bench::Nothing", header: "bench_nothing.h"}
  S295: {call: "bench::Nothing", header: "bench_nothing.h"}
  S296: {call: "bench::Nothing", header: "bench_nothing.h"}
  S297: {call: "bench::Nothing", header: "bench_nothing.h"}
  S298: {call: "bench::Nothing", header: "bench_nothing.h"}
  S299: {call: "bench::Nothing", header: "bench_nothing.h"}
  S300: {call: "bench::Nothing", header: "bench_nothing.h"}
  S301: {call: "bench::Nothing", header: "bench_nothing.h"}
  S302: {call: "bench::Nothing", header: "bench_nothing.h"}
  S303: {call: "bench::Nothing", header: "bench_nothing.h"}
  S304: {call: "bench::Nothing", header: "bench_nothing.h"}
  S305: {call: "bench::Nothing", header: "bench_nothing.h"}
  S306: {call: "bench::Nothing", header: "bench_nothing.h"}
  S307: {call: "bench::Nothing", header: "bench_nothing.h"}
  S308: {call: "bench::Nothing", header: "bench_nothing.h"}
  S309: {call: "bench::Nothing", header: "bench_nothing.h"}
  S310: {call: "bench::Nothing", header: "bench_nothing.h"}
  S311: {call: "bench::Nothing", header: "bench_nothing.h"}
  S312: {call: "bench::Nothing", header: "bench_nothing.h"}
  S313: {call: "bench::Nothing", header: "bench_nothing.h"}
  S314: {call: "bench::Nothing", header: "bench_nothing.h"}
  S315: {call: "bench::Nothing", header: "bench_nothing.h"}
  S316: {call: "bench::Nothing", header: "bench_nothing.h"}
  S317: {call: "bench::Nothing", header: "bench_nothing.h"}
  S318: {call: "bench::Nothing", header: "bench_nothing.h"}
  S319: {call: "bench::Nothing", header: "bench_nothing.h"}
  S320: {call: "bench::Nothing", header: "bench_nothing.h"}
  S321: {call: "bench::Nothing", header: "bench_nothing.h"}
  S322: {call: "bench::Nothing", header: "bench_nothing.h"}
  S323: {call: "bench::Nothing", header: "bench_nothing.h"}
  S324: {call: "bench::Nothing", header: "bench_nothing.h"}
  S325: {call: "bench::Nothing", header: "bench_nothing.h"}
  S326: {call: "bench::Nothing", header: "bench_nothing.h"}
  S327: {call: "bench::Nothing", header: "bench_nothing.h"}
  S328: {call: "bench::Nothing", header: "bench_nothing.h"}
  S329: {call: "bench::Nothing", header: "bench_nothing.h"}
  S330: {call: "bench::Nothing", header: "bench_nothing.h"}
  S331: {call: "bench::Nothing", header: "bench_nothing.h"}
  S332: {call: "bench::Nothing", header: "bench_nothing.h"}
  S333: {call: "bench::Nothing", header: "bench_nothing.h"}
  S334: {call: "bench::Nothing", header: "bench_nothing.h"}
  S335: {call: "bench::Nothing", header: "bench_nothing.h"}
  S336: {call: "bench::Nothing", header: "bench_nothing.h"}
  S337: {call: "bench::Nothing", header: "bench_nothing.h"}
  S338: {call: "bench::Nothing", header: "bench_nothing.h"}
  S339: {call: "bench::Nothing", header: "bench_nothing.h"}
  S340: {call: "bench::Nothing", header: "bench_nothing.h"}
  S341: {call: "bench::Nothing", header: "bench_nothing.h"}
  S342: {call: "bench::Nothing", header: "bench_nothing.h"}
  S343: {call: "bench::Nothing", header: "bench_nothing.h"}
  S344: {call: "bench::Nothing", header: "bench_nothing.h"}
  S345: {call: "bench::Nothing", header: "bench_nothing.h"}
  S346: {call: "bench::Nothing", header: "bench_nothing.h"}
  S347: {call: "bench::Nothing", header: "bench_nothing.h"}
  S348: {call: "bench::Nothing", header: "bench_nothing.h"}
  S349: {call: "bench::Nothing", header: "bench_nothing.h"}
  S350: {call: "bench::Nothing", header: "bench_nothing.h"}
  S351: {call: "bench::Nothing", header: "bench_nothing.h"}
  S352: {call: "bench::Nothing", header: "bench_nothing.h"}
  S353: {call: "bench::Nothing", header: "bench_nothing.h"}
  S354: {call: "bench::Nothing", header: "bench_nothing.h"}
  S355: {call: "bench::Nothing", header: "bench_nothing.h"}
  S356: {call: "bench::Nothing", header: "bench_nothing.h"}
  S357: {call: "bench::Nothing", header: "bench_nothing.h"}
  S358: {call: "bench::Nothing", header: "bench_nothing.h"}
  S359: {call: "bench::Nothing", header: "bench_nothing.h"}
  S360: {call: "bench::Nothing", header: "bench_nothing.h"}
  S361: {call: "bench::Nothing", header: "bench_nothing.h"}
  S362: {call: "bench::Nothing", header: "bench_nothing.h"}
  S363: {call: "bench::Nothing", header: "bench_nothing.h"}
  S364: {call: "bench::Nothing", header: "bench_nothing.h"}
  S365: {call: "bench::Nothing", header: "bench_nothing.h"}
  S366: {call: "bench::Nothing", header: "bench_nothing.h"}
  S367: {call: "bench::Nothing", header: "bench_nothing.h"}
  S368: {call: "bench::Nothing", header: "bench_nothing.h"}
  S369: {call: "bench::Nothing", header: "bench_nothing.h"}
  S370: {call: "bench::Nothing", header: "bench_nothing.h"}
  S371: {call: "bench::Nothing", header: "bench_nothing.h"}
  S372: {call: "bench::Nothing", header: "bench_nothing.h"}
  S373: {call: "bench::Nothing", header: "bench_nothing.h"}
  S374: {call: "bench::Nothing", header: "bench_nothing.h"}
  S375: {call: "bench::Nothing", header: "bench_nothing.h"}
  S376: {call: "bench::Nothing", header: "bench_nothing.h"}
  S377: {call: "bench::Nothing", header: "bench_nothing.h"}
  S378: {call: "bench::Nothing", header: "bench_nothing.h"}
  S379: {call: "bench::Nothing", header: "bench_nothing.h"}
  S380: {call: "bench::Nothing", header: "bench_nothing.h"}
  S381: {call: "bench::Nothing", header: "bench_nothing.h"}
  S382: {call: "bench::Nothing", header: "bench_nothing.h"}
  S383: {call: "bench::Nothing", header: "bench_nothing.h"}
  S384: {call: "bench::Nothing", header: "bench_nothing.h"}
  S385: {call: "bench::Nothing", header: "bench_nothing.h"}
  S386: {call: "bench::Nothing", header: "bench_nothing.h"}
  S387: {call: "bench::Nothing", header: "bench_nothing.h"}
  S388: {call: "bench::Nothing", header: "bench_nothing.h"}
  S389: {call: "bench::Nothing", header: "bench_nothing.h"}
  S390: {call: "bench::Nothing", header: "bench_nothing.h"}
  S391: {call: "bench::Nothing", header: "bench_nothing.h"}
  S392: {call: "bench::Nothing", header: "bench_nothing.h"}
  S393: {call: "bench::Nothing", header: "bench_nothing.h"}
  S394: {call: "bench::Nothing", header: "bench_nothing.h"}
  S395: {call: "bench::Nothing", header: "bench_nothing.h"}
  S396: {call: "bench::Nothing", header: "bench_nothing.h"}
  S397: {call: "bench::Nothing", header: "bench_nothing.h"}
  S398: {call: "bench::Nothing", header: "bench_nothing.h"}
  S399: {call: "bench::Nothing", header: "bench_nothing.h"}
  S400: {call: "bench::Nothing", header: "bench_nothing.h"}
  S401: {call: "bench::Nothing", header: "bench_nothing.h"}
  S402: {call: "bench::Nothing", header: "bench_nothing.h"}
  S403: {call: "bench::Nothing", header: "bench_nothing.h"}
  S404: {call: "bench::Nothing", header: "bench_nothing.h"}
  S405: {call: "bench::Nothing", header: "bench_nothing.h"}
  S406: {call: "bench::Nothing", header: "bench_nothing.h"}
  S407: {call: "bench::Nothing", header: "bench_nothing.h"}
  S408: {call: "bench::Nothing", header: "bench_nothing.h"}
  S409: {call: "bench::Nothing", header: "bench_nothing.h"}
  S410: {call: "bench::Nothing", header: "bench_nothing.h"}
  S411: {call: "bench::Nothing", header: "bench_nothing.h"}
  S412: {call: "bench::Nothing", header: "bench_nothing.h"}
  S413: {call: "bench::Nothing", header: "bench_nothing.h"}
  S414: {call: "bench::Nothing", header: "bench_nothing.h"}
  S415: {call: "bench::Nothing", header: "bench_nothing.h"}
  S416: {call: "bench::Nothing", header: "bench_nothing.h"}
  S417: {call: "bench::Nothing", header: "bench_nothing.h"}
  S418: {call: "bench::Nothing", header: "bench_nothing.h"}
  S419: {call: "bench::Nothing", header: "bench_nothing.h"}
  S420: {call: "bench::Nothing", header: "bench_nothing.h"}
  S421: {call: "bench::Nothing", header: "bench_nothing.h"}
  S422: {call: "bench::Nothing", header: "bench_nothing.h"}
  S423: {call: "bench::Nothing", header: "bench_nothing.h"}
  S424: {call: "bench::Nothing", header: "bench_nothing.h"}
  S425: {call: "bench::Nothing", header: "bench_nothing.h"}
  S426: {call: "bench::Nothing", header: "bench_nothing.h"}
  S427: {call: "bench::Nothing", header: "bench_nothing.h"}
  S428: {call: "bench::Nothing", header: "bench_nothing.h"}
  S429: {call: "bench::Nothing", header: "bench_nothing.h"}
  S430: {call: "bench::Nothing", header: "bench_nothing.h"}
  S431: {call: "bench::Nothing", header: "bench_nothing.h"}
  S432: {call: "bench::Nothing", header: "bench_nothing.h"}
  S433: {call: "bench::Nothing", header: "bench_nothing.h"}
  S434: {call: "bench::Nothing", header: "bench_nothing.h"}
  S435: {call: "bench::Nothing", header: "bench_nothing.h"}
  S436: {call: "bench::Nothing", header: "bench_nothing.h"}
  S437: {call: "bench::Nothing", header: "bench_nothing.h"}
  S438: {call: "bench::Nothing", header: "bench_nothing.h"}
  S439: {call: "bench::Nothing", header: "bench_nothing.h"}
  S440: {call: "bench::Nothing", header: "bench_nothing.h"}
  S441: {call: "bench::Nothing", header: "bench_nothing.h"}
  S442: {call: "bench::Nothing", header: "bench_nothing.h"}
  S443: {call: "bench::Nothing", header: "bench_nothing.h"}
  S444: {call: "bench::Nothing", header: "bench_nothing.h"}
  S445: {call: "bench::Nothing", header: "bench_nothing.h"}
  S446: {call: "bench::Nothing", header: "bench_nothing.h"}
  S447: {call: "bench::Nothing", header: "bench_nothing.h"}
  S448: {call: "bench::Nothing", header: "bench_nothing.h"}
  S449: {call: "bench::Nothing", header: "bench_nothing.h"}
  S450: {call: "bench::Nothing", header: "bench_nothing.h"}
  S451: {call: "bench::Nothing", header: "bench_nothing.h"}
  S452: {call: "bench::Nothing", header: "bench_nothing.h"}
  S453: {call: "bench::Nothing", header: "bench_nothing.h"}
  S454: {call: "bench::Nothing", header: "bench_nothing.h"}
  S455: {call: "bench::Nothing", header: "bench_nothing.h"}
  S456: {call: "bench::Nothing", header: "bench_nothing.h"}
  S457: {call: "bench::Nothing", header: "bench_nothing.h"}
  S458: {call: "bench::Nothing", header: "bench_nothing.h"}
  S459: {call: "bench::Nothing", header: "bench_nothing.h"}
  S460: {call: "bench::Nothing", header: "bench_nothing.h"}
  S461: {call: "bench::Nothing", header: "bench_nothing.h"}
  S462: {call: "bench::Nothing", header: "bench_nothing.h"}
  S463: {call: "bench::Nothing", header: "bench_nothing.h"}
  S464: {call: "bench::Nothing", header: "bench_nothing.h"}
  S465: {call: "bench::Nothing", header: "bench_nothing.h"}
  S466: {call: "bench::Nothing", header: "bench_nothing.h"}
  S467: {call: "bench::Nothing", header: "bench_nothing.h"}
  S468: {call: "bench::Nothing", header: "bench_nothing.h"}
  S469: {call: "bench::Nothing", header: "bench_nothing.h"}
  S470: {call: "bench::Nothing", header: "bench_nothing.h"}
  S471: {call: "bench::Nothing", header: "bench_nothing.h"}
  S472: {call: "bench::Nothing", header: "bench_nothing.h"}
  S473: {call: "bench::Nothing", header: "bench_nothing.h"}
  S474: {call: "bench::Nothing", header: "bench_nothing.h"}
  S475: {call: "bench::Nothing", header: "bench_nothing.h"}
  S476: {call: "bench::Nothing", header: "bench_nothing.h"}
  S477: {call: "bench::Nothing", header: "bench_nothing.h"}
  S478: {call: "bench::Nothing", header: "bench_nothing.h"}
  S479: {call: "bench::Nothing", header: "bench_nothing.h"}
  S480: {call: "bench::Nothing", header: "bench_nothing.h"}
  S481: {call: "bench::Nothing", header: "bench_nothing.h"}
  S482: {call: "bench::Nothing", header: "bench_nothing.h"}
  S483: {call: "bench::Nothing", header: "bench_nothing.h"}
  S484: {call: "bench::Nothing", header: "bench_nothing.h"}
  S485: {call: "bench::Nothing", header: "bench_nothing.h"}
  S486: {call: "bench::Nothing", header: "bench_nothing.h"}
  S487: {call: "bench::Nothing", header: "bench_nothing.h"}
  S488: {call: "bench::Nothing", header: "bench_nothing.h"}
  S489: {call: "bench::Nothing", header: "bench_nothing.h"}
  S490: {call: "bench::Nothing", header: "bench_nothing.h"}
  S491: {call: "bench::Nothing", header: "bench_nothing.h"}
  S492: {call: "bench::Nothing", header: "bench_nothing.h"}
  S493: {call: "bench::Nothing", header: "bench_nothing.h"}
  S494: {call: "bench::Nothing", header: "bench_nothing.h"}
  S495: {call: "bench::Nothing", header: "bench_nothing.h"}
  S496: {call: "bench::Nothing", header: "bench_nothing.h"}
  S497: {call: "bench::Nothing", header: "bench_nothing.h"}
  S498: {call: "bench::Nothing", header: "bench_nothing.h"}
  S499: {call: "bench::Nothing", header: "bench_nothing.h"}
  S500: {call: "bench::Nothing", header: "bench_nothing.h"}
  S501: {call: "bench::Nothing", header: "bench_nothing.h"}
  S502: {call: "bench::Nothing", header: "bench_nothing.h"}
  S503: {call: "bench::Nothing", header: "bench_nothing.h"}
  S504: {call: "bench::Nothing", header: "bench_nothing.h"}
  S505: {call: "bench::Nothing", header: "bench_nothing.h"}
  S506: {call: "bench::Nothing", header: "bench_nothing.h"}
  S507: {call: "bench::Nothing", header: "bench_nothing.h"}
  S508: {call: "bench::Nothing", header: "bench_nothing.h"}
  S509: {call: "bench::Nothing", header: "bench_nothing.h"}
  S510: {call: "bench::Nothing", header: "bench_nothing.h"}
  S511: {call: "bench::Nothing", header: "bench_nothing.h"}
  S512: {call: "bench::Nothing", header: "bench_nothing.h"}
  S513: {call: "bench::Nothing", header: "bench_nothing.h"}
  S514: {call: "bench::Nothing", header: "bench_nothing.h"}
  S515: {call: "bench::Nothing", header: "bench_nothing.h"}
  S516: {call: "bench::Nothing", header: "bench_nothing.h"}
  S517: {call: "bench::Nothing", header: "bench_nothing.h"}
  S518: {call: "bench::Nothing", header: "bench_nothing.h"}
  S519: {call: "bench::Nothing", header: "bench_nothing.h"}
  S520: {call: "bench::Nothing", header: "bench_nothing.h"}
  S521: {call: "bench::Nothing", header: "bench_nothing.h"}
  S522: {call: "bench::Nothing", header: "bench_nothing.h"}
  S523: {call: "bench::Nothing", header: "bench_nothing.h"}
  S524: {call: "bench::Nothing", header: "bench_nothing.h"}
  S525: {call: "bench::Nothing", header: "bench_nothing.h"}
  S526: {call: "bench::Nothing", header: "bench_nothing.h"}
  S527: {call: "bench::Nothing", header: "bench_nothing.h"}
  S528: {call: "bench::Nothing", header: "bench_nothing.h"}
  S529: {call: "bench::Nothing", header: "bench_nothing.h"}
  S530: {call: "bench::Nothing", header: "bench_nothing.h"}
  S531: {call: "bench::Nothing", header: "bench_nothing.h"}
  S532: {call: "bench::Nothing", header: "bench_nothing.h"}
  S533: {call: "bench::Nothing", header: "bench_nothing.h"}
  S534: {call: "bench::Nothing", header: "bench_nothing.h"}
  S535: {call: "bench::Nothing", header: "bench_nothing.h"}
  S536: {call: "bench::Nothing", header: "bench_nothing.h"}
  S537: {call: "bench::Nothing", header: "bench_nothing.h"}
  S538: {call: "bench::Nothing", header: "bench_nothing.h"}
  S539: {call: "bench::Nothing", header: "bench_nothing.h"}
  S540: {call: "bench::Nothing", header: "bench_nothing.h"}
  S541: {call: "bench::Nothing", header: "bench_nothing.h"}
  S542: {call: "bench::Nothing", header: "bench_nothing.h"}
  S543: {call: "bench::Nothing", header: "bench_nothing.h"}
  S544: {call: "bench::Nothing", header: "bench_nothing.h"}
  S545: {call: "bench::Nothing", header: "bench_nothing.h"}
  S546: {call: "bench::Nothing", header: "bench_nothing.h"}
  S547: {call: "bench::Nothing", header: "bench_nothing.h"}
  S548: {call: "bench::Nothing", header: "bench_nothing.h"}
  S549: {call: "bench::Nothing", header: "bench_nothing.h"}
  S550: {call: "bench::Nothing", header: "bench_nothing.h"}
  S551: {call: "bench::Nothing", header: "bench_nothing.h"}
  S552: {call: "bench::Nothing", header: "bench_nothing.h"}
  S553: {call: "bench::Nothing", header: "bench_nothing.h"}
  S554: {call: "bench::Nothing", header: "bench_nothing.h"}
  S555: {call: "bench::Nothing", header: "bench_nothing.h"}
  S556: {call: "bench::Nothing", header: "bench_nothing.h"}
  S557: {call: "bench::Nothing", header: "bench_nothing.h"}
  S558: {call: "bench::Nothing", header: "bench_nothing.h"}
  S559: {call: "bench::Nothing", header: "bench_nothing.h"}
  S560: {call: "bench::Nothing", header: "bench_nothing.h"}
  S561: {call: "bench::Nothing", header: "bench_nothing.h"}
  S562: {call: "bench::Nothing", header: "bench_nothing.h"}
  S563: {call: "bench::Nothing", header: "bench_nothing.h"}
  S564: {call: "bench::Nothing", header: "bench_nothing.h"}
  S565: {call: "bench::Nothing", header: "bench_nothing.h"}
  S566: {call: "bench::Nothing", header: "bench_nothing.h"}
  S567: {call: "bench::Nothing", header: "bench_nothing.h"}
  S568: {call: "bench::Nothing", header: "bench_nothing.h"}
  S569: {call: "bench::Nothing", header: "bench_nothing.h"}
  S570: {call: "bench::Nothing", header: "bench_nothing.h"}
  S571: {call: "bench::Nothing", header: "bench_nothing.h"}
  S572: {call: "bench::Nothing", header: "bench_nothing.h"}
  S573: {call: "bench::Nothing", header: "bench_nothing.h"}
  S574: {call: "bench::Nothing", header: "bench_nothing.h"}
  S575: {call: "bench::Nothing", header: "bench_nothing.h"}
  S576: {call: "bench::Nothing", header: "bench_nothing.h"}
  S577: {call: "bench::Nothing", header: "bench_nothing.h"}
  S578: {call: "bench::Nothing", header: "bench_nothing.h"}
  S579: {call: "bench::Nothing", header: "bench_nothing.h"}
  S580: {call: "bench::Nothing", header: "bench_nothing.h"}
  S581: {call: "bench::Nothing", header: "bench_nothing.h"}
  S582: {call: "bench::Nothing", header: "bench_nothing.h"}
  S583: {call: "bench::Nothing", header: "bench_nothing.h"}
  S584: {call: "bench::Nothing", header: "bench_nothing.h"}
  S585: {call: "bench::Nothing", header: "bench_nothing.h"}
  S586: {call: "bench::Nothing", header: "bench_nothing.h"}
  S587: {call: "bench::Nothing", header: "bench_nothing.h"}
  S588: {call: "bench::Nothing", header: "bench_nothing.h"}
  S589: {call: "bench::Nothing", header: "bench_nothing.h"}
  S590: {call: "bench::Nothing", header: "bench_nothing.h"}
  S591: {call: "bench::Nothing", header: "bench_nothing.h"}
  S592: {call: "bench::Nothing", header: "bench_nothing.h"}
  S593: {call: "bench::Nothing", header: "bench_nothing.h"}
  S594: {call: "bench::Nothing", header: "bench_nothing.h"}
  S595: {call: "bench::Nothing", header: "bench_nothing.h"}
  S596: {call: "bench::Nothing", header: "bench_nothing.h"}
  S597: {call: "bench::Nothing", header: "bench_nothing.h"}
  S598: {call: "bench::Nothing", header: "bench_nothing.h"}
  S599: {call: "bench::Nothing", header: "bench_nothing.h"}
  S600: {call: "bench::Nothing", header: "bench_nothing.h"}
  S601: {call: "bench::Nothing", header: "bench_nothing.h"}
  S602: {call: "bench::Nothing", header: "bench_nothing.h"}
  S603: {call: "bench::Nothing", header: "bench_nothing.h"}
  S604: {call: "bench::Nothing", header: "bench_nothing.h"}
  S605: {call: "bench::Nothing", header: "bench_nothing.h"}
  S606: {call: "bench::Nothing", header: "bench_nothing.h"}
  S607: {call: "bench::Nothing", header: "bench_nothing.h"}
  S608: {call: "bench::Nothing", header: "bench_nothing.h"}
  S609: {call: "bench::Nothing", header: "bench_nothing.h"}
  S610: {call: "bench::Nothing", header: "bench_nothing.h"}
  S611: {call: "bench::Nothing", header: "bench_nothing.h"}
  S612: {call: "bench::Nothing", header: "bench_nothing.h"}
  S613: {call: "bench::Nothing", header: "bench_nothing.h"}
  S614: {call: "bench::Nothing", header: "bench_nothing.h"}
  S615: {call: "bench::Nothing", header: "bench_nothing.h"}
  S616: {call: "bench::Nothing", header: "bench_nothing.h"}
  S617: {call: "bench::Nothing", header: "bench_nothing.h"}
  S618: {call: "bench::Nothing", header: "bench_nothing.h"}
  S619: {call: "bench::Nothing", header: "bench_nothing.h"}
  S620: {call: "bench::Nothing", header: "bench_nothing.h"}
  S621: {call: "bench::Nothing", header: "bench_nothing.h"}
  S622: {call: "bench::Nothing", header: "bench_nothing.h"}
  S623: {call: "bench::Nothing", header: "bench_nothing.h"}
  S624: {call: "bench::Nothing", header: "bench_nothing.h"}
  S625: {call: "bench::Nothing", header: "bench_nothing.h"}
  S626: {call: "bench::Nothing", header: "bench_nothing.h"}
  S627: {call: "bench::Nothing", header: "bench_nothing.h"}
  S628: {call: "bench::Nothing", header: "bench_nothing.h"}
  S629: {call: "bench::Nothing", header: "bench_nothing.h"}
  S630: {call: "bench::Nothing", header: "bench_nothing.h"}
  S631: {call: "bench::Nothing", header: "bench_nothing.h"}
  S632: {call: "bench::Nothing", header: "bench_nothing.h"}
  S633: {call: "bench::Nothing", header: "bench_nothing.h"}
  S634: {call: "bench::Nothing", header: "bench_nothing.h"}
  S635: {call: "bench::Nothing", header: "bench_nothing.h"}
  S636: {call: "bench::Nothing", header: "bench_nothing.h"}
  S637: {call: "bench::Nothing", header: "bench_nothing.h"}
  S638: {call: "bench::Nothing", header: "bench_nothing.h"}
  S639: {call: "bench::Nothing", header: "bench_nothing.h"}
  S640: {call: "bench::Nothing", header: "bench_nothing.h"}
  S641: {call: "bench::Nothing", header: "bench_nothing.h"}
  S642: {call: "bench::Nothing", header: "bench_nothing.h"}
  S643: {call: "bench::Nothing", header: "bench_nothing.h"}
  S644: {call: "bench::Nothing", header: "bench_nothing.h"}
  S645: {call: "bench::Nothing", header: "bench_nothing.h"}
  S646: {call: "bench::Nothing", header: "bench_nothing.h"}
  S647: {call: "bench::Nothing", header: "bench_nothing.h"}
  S648: {call: "bench::Nothing", header: "bench_nothing.h"}
  S649: {call: "bench::Nothing", header: "bench_nothing.h"}
  S650: {call: "bench::Nothing", header: "bench_nothing.h"}
  S651: {call: "bench::Nothing", header: "bench_nothing.h"}
  S652: {call: "bench::Nothing", header: "bench_nothing.h"}
  S653: {call: "bench::Nothing", header: "bench_nothing.h"}
  S654: {call: "bench::Nothing", header: "bench_nothing.h"}
  S655: {call: "bench::Nothing", header: "bench_nothing.h"}
  S656: {call: "bench::Nothing", header: "bench_nothing.h"}
  S657: {call: "bench::Nothing", header: "bench_nothing.h"}
  S658: {call: "bench::Nothing", header: "bench_nothing.h"}
  S659: {call: "bench::Nothing", header: "bench_nothing.h"}
  S660: {call: "bench::Nothing", header: "bench_nothing.h"}
  S661: {call: "bench::Nothing", header: "bench_nothing.h"}
  S662: {call: "bench::Nothing", header: "bench_nothing.h"}
  S663: {call: "bench::Nothing", header: "bench_nothing.h"}
  S664: {call: "bench::Nothing", header: "bench_nothing.h"}
  S665: {call: "bench::Nothing", header: "bench_nothing.h"}
  S666: {call: "bench::Nothing", header: "bench_nothing.h"}
  S667: {call: "bench::Nothing", header: "bench_nothing.h"}
  S668: {call: "bench::Nothing", header: "bench_nothing.h"}
  S669: {call: "bench::Nothing", header: "bench_nothing.h"}
  S670: {call: "bench::Nothing", header: "bench_nothing.h"}
  S671: {call: "bench::Nothing", header: "bench_nothing.h"}
  S672: {call: "bench::Nothing", header: "bench_nothing.h"}
  S673: {call: "bench::Nothing", header: "bench_nothing.h"}
  S674: {call: "bench::Nothing", header: "bench_nothing.h"}
  S675: {call: "bench::Nothing", header: "bench_nothing.h"}
  S676: {call: "bench::Nothing", header: "bench_nothing.h"}
  S677: {call: "bench::Nothing", header: "bench_nothing.h"}
  S678: {call: "bench::Nothing", header: "bench_nothing.h"}
  S679: {call: "bench::Nothing", header: "bench_nothing.h"}
  S680: {call: "bench::Nothing", header: "bench_nothing.h"}
  S681: {call: "bench::Nothing", header: "bench_nothing.h"}
  S682: {call: "bench::Nothing", header: "bench_nothing.h"}
  S683: {call: "bench::Nothing", header: "bench_nothing.h"}
  S684: {call: "bench::Nothing", header: "bench_nothing.h"}
  S685: {call: "bench::Nothing", header: "bench_nothing.h"}
  S686: {call: "bench::Nothing", header: "bench_nothing.h"}
  S687: {call: "bench::Nothing", header: "bench_nothing.h"}
  S688: {call: "bench::Nothing", header: "bench_nothing.h"}
  S689: {call: "bench::Nothing", header: "bench_nothing.h"}
  S690: {call: "bench::Nothing", header: "bench_nothing.h"}
  S691: {call: "bench::Nothing", header: "bench_nothing.h"}
  S692: {call: "bench::Nothing", header: "bench_nothing.h"}
  S693: {call: "bench::Nothing", header: "bench_nothing.h"}
  S694: {call: "bench::Nothing", header: "bench_nothing.h"}
  S695: {call: "bench::Nothing", header: "bench_nothing.h"}
  S696: {call: "bench::Nothing", header: "bench_nothing.h"}
  S697: {call: "bench::Nothing", header: "bench_nothing.h"}
  S698: {call: "bench::Nothing", header: "bench_nothing.h"}
  S699: {call: "bench::Nothing", header: "bench_nothing.h"}
  S700: {call: "bench::Nothing", header: "bench_nothing.h"}
  S701: {call: "bench::Nothing", header: "bench_nothing.h"}
  S702: {call: "bench::Nothing", header: "bench_nothing.h"}
  S703: {call: "bench::Nothing", header: "bench_nothing.h"}
  S704: {call: "bench::Nothing", header: "bench_nothing.h"}
  S705: {call: "bench::Nothing", header: "bench_nothing.h"}
  S706: {call: "bench::Nothing", header: "bench_nothing.h"}
  S707: {call: "bench::Nothing", header: "bench_nothing.h"}
  S708: {call: "bench::Nothing", header: "bench_nothing.h"}
  S709: {call: "bench::Nothing", header: "bench_nothing.h"}
  S710: {call: "bench::Nothing", header: "bench_nothing.h"}
  S711: {call: "bench::Nothing", header: "bench_nothing.h"}
  S712: {call: "bench::Nothing", header: "bench_nothing.h"}
  S713: {call: "bench::Nothing", header: "bench_nothing.h"}
  S714: {call: "bench::Nothing", header: "bench_nothing.h"}
  S715: {call: "bench::Nothing", header: "bench_nothing.h"}
  S716: {call: "bench::Nothing", header: "bench_nothing.h"}
  S717: {call: "bench::Nothing", header: "bench_nothing.h"}
  S718: {call: "bench::Nothing", header: "bench_nothing.h"}
  S719: {call: "bench::Nothing", header: "bench_nothing.h"}
  S720: {call: "bench::Nothing", header: "bench_nothing.h"}
  S721: {call: "bench::Nothing", header: "bench_nothing.h"}
  S722: {call: "bench::Nothing", header: "bench_nothing.h"}
  S723: {call: "bench::Nothing", header: "bench_nothing.h"}
  S724: {call: "bench::Nothing", header: "bench_nothing.h"}
  S725: {call: "bench::Nothing", header: "bench_nothing.h"}
  S726: {call: "bench::Nothing", header: "bench_nothing.h"}
  S727: {call: "bench::Nothing", header: "bench_nothing.h"}
  S728: {call: "bench::Nothing", header: "bench_nothing.h"}
  S729: {call: "bench::Nothing", header: "bench_nothing.h"}
  S730: {call: "bench::Nothing", header: "bench_nothing.h"}
  S731: {call: "bench::Nothing", header: "bench_nothing.h"}
  S732: {call: "bench::Nothing", header: "bench_nothing.h"}
  S733: {call: "bench::Nothing", header: "bench_nothing.h"}
  S734: {call: "bench::Nothing", header: "bench_nothing.h"}
  S735: {call: "bench::Nothing", header: "bench_nothing.h"}
  S736: {call: "bench::Nothing", header: "bench_nothing.h"}
  S737: {call: "bench::Nothing", header: "bench_nothing.h"}
  S738: {call: "bench::Nothing", header: "bench_nothing.h"}
  S739: {call: "bench::Nothing", header: "bench_nothing.h"}
  S740: {call: "bench::Nothing", header: "bench_nothing.h"}
  S741: {call: "bench::Nothing", header: "bench_nothing.h"}
  S742: {call: "bench::Nothing", header: "bench_nothing.h"}
  S743: {call: "bench::Nothing", header: "bench_nothing.h"}
  S744: {call: "bench::Nothing", header: "bench_nothing.h"}
  S745: {call: "bench::Nothing", header: "bench_nothing.h"}
  S746: {call: "bench::Nothing", header: "bench_nothing.h"}
  S747: {call: "bench::Nothing", header: "bench_nothing.h"}
  S748: {call: "bench::Nothing", header: "bench_nothing.h"}
  S749: {call: "bench::Nothing", header: "bench_nothing.h"}
  S750: {call: "bench::Nothing", header: "bench_nothing.h"}
  S751: {call: "bench::Nothing", header: "bench_nothing.h"}
  S752: {call: "bench::Nothing", header: "bench_nothing.h"}
  S753: {call: "bench::Nothing", header: "bench_nothing.h"}
  S754: {call: "bench::Nothing", header: "bench_nothing.h"}
  S755: {call: "bench::Nothing", header: "bench_nothing.h"}
  S756: {call: "bench::Nothing", header: "bench_nothing.h"}
  S757: {call: "bench::Nothing", header: "bench_nothing.h"}
  S758: {call: "bench::Nothing", header: "bench_nothing.h"}
  S759: {call: "bench::Nothing", header: "bench_nothing.h"}
  S760: {call: "bench::Nothing", header: "bench_nothing.h"}
  S761: {call: "bench::Nothing", header: "bench_nothing.h"}
  S762: {call: "bench::Nothing", header: "bench_nothing.h"}
  S763: {call: "bench::Nothing", header: "bench_nothing.h"}
  S764: {call: "bench::Nothing", header: "bench_nothing.h"}
  S765: {call: "bench::Nothing", header: "bench_nothing.h"}
  S766: {call: "bench::Nothing", header: "bench_nothing.h"}
  S767: {call: "bench::Nothing", header: "bench_nothing.h"}
  S768: {call: "bench::Nothing", header: "bench_nothing.h"}
  S769: {call: "bench::Nothing", header: "bench_nothing.h"}
  S770: {call: "bench::Nothing", header: "bench_nothing.h"}
  S771: {call: "bench::Nothing", header: "bench_nothing.h"}
  S772: {call: "bench::Nothing", header: "bench_nothing.h"}
  S773: {call: "bench::Nothing", header: "bench_nothing.h"}
  S774: {call: "bench::Nothing", header: "bench_nothing.h"}
  S775: {call: "bench::Nothing", header: "bench_nothing.h"}
  S776: {call: "bench::Nothing", header: "bench_nothing.h"}
  S777: {call: "bench::Nothing", header: "bench_nothing.h"}
  S778: {call: "bench::Nothing", header: "bench_nothing.h"}
  S779: {call: "bench::Nothing", header: "bench_nothing.h"}
  S780: {call: "bench::Nothing", header: "bench_nothing.h"}
  S781: {call: "bench::Nothing", header: "bench_nothing.h"}
  S782: {call: "bench::Nothing", header: "bench_nothing.h"}
  S783: {call: "bench::Nothing", header: "bench_nothing.h"}
  S784: {call: "bench::Nothing", header: "bench_nothing.h"}
  S785: {call: "bench::Nothing", header: "bench_nothing.h"}
  S786: {call: "bench::Nothing", header: "bench_nothing.h"}
  S787: {call: "bench::Nothing", header: "bench_nothing.h"}
  S788: {call: "bench::Nothing", header: "bench_nothing.h"}
  S789: {call: "bench::Nothing", header: "bench_nothing.h"}
  S790: {call: "bench::Nothing", header: "bench_nothing.h"}
  S791: {call: "bench::Nothing", header: "bench_nothing.h"}
  S792: {call: "bench::Nothing", header: "bench_nothing.h"}
  S793: {call: "bench::Nothing", header: "bench_nothing.h"}
  S794: {call: "bench::Nothing", header: "bench_nothing.h"}
  S795: {call: "bench::Nothing", header: "bench_nothing.h"}
  S796: {call: "bench::Nothing", header: "bench_nothing.h"}
  S797: {call: "bench::Nothing", header: "bench_nothing.h"}
  S798: {call: "bench::Nothing", header: "bench_nothing.h"}
  S799: {call: "bench::Nothing", header: "bench_nothing.h"}
  S800: {call: "bench::Nothing", header: "bench_nothing.h"}
  S801: {call: "bench::Nothing", header: "bench_nothing.h"}
  S802: {call: "bench::Nothing", header: "bench_nothing.h"}
  S803: {call: "bench::Nothing", header: "bench_nothing.h"}
  S804: {call: "bench::Nothing", header: "bench_nothing.h"}
  S805: {call: "bench::Nothing", header: "bench_nothing.h"}
  S806: {call: "bench::Nothing", header: "bench_nothing.h"}
  S807: {call: "bench::Nothing", header: "bench_nothing.h"}
  S808: {call: "bench::Nothing", header: "bench_nothing.h"}
  S809: {call: "bench::Nothing", header: "bench_nothing.h"}
  S810: {call: "bench::Nothing", header: "bench_nothing.h"}
  S811: {call: "bench::Nothing", header: "bench_nothing.h"}
  S812: {call: "bench::Nothing", header: "bench_nothing.h"}
  S813: {call: "bench::Nothing", header: "bench_nothing.h"}
  S814: {call: "bench::Nothing", header: "bench_nothing.h"}
  S815: {call: "bench::Nothing", header: "bench_nothing.h"}
  S816: {call: "bench::Nothing", header: "bench_nothing.h"}
  S817: {call: "bench::Nothing", header: "bench_nothing.h"}
  S818: {call: "bench::Nothing", header: "bench_nothing.h"}
  S819: {call: "bench::Nothing", header: "bench_nothing.h"}
  S820: {call: "bench::Nothing", header: "bench_nothing.h"}
  S821: {call: "bench::Nothing", header: "bench_nothing.h"}
  S822: {call: "bench::Nothing", header: "bench_nothing.h"}
  S823: {call: "bench::Nothing", header: "bench_nothing.h"}
  S824: {call: "bench::Nothing", header: "bench_nothing.h"}
  S825: {call: "bench::Nothing", header: "bench_nothing.h"}
  S826: {call: "bench::Nothing", header: "bench_nothing.h"}
  S827: {call: "bench::Nothing", header: "bench_nothing.h"}
  S828: {call: "bench::Nothing", header: "bench_nothing.h"}
  S829: {call: "bench::Nothing", header: "bench_nothing.h"}
  S830: {call: "bench::Nothing", header: "bench_nothing.h"}
  S831: {call: "bench::Nothing", header: "bench_nothing.h"}
  S832: {call: "bench::Nothing", header: "bench_nothing.h"}
  S833: {call: "bench::Nothing", header: "bench_nothing.h"}
  S834: {call: "bench::Nothing", header: "bench_nothing.h"}
  S835: {call: "bench::Nothing", header: "bench_nothing.h"}
  S836: {call: "bench::Nothing", header: "bench_nothing.h"}
  S837: {call: "bench::Nothing", header: "bench_nothing.h"}
  S838: {call: "bench::Nothing", header: "bench_nothing.h"}
  S839: {call: "bench::Nothing", header: "bench_nothing.h"}
  S840: {call: "bench::Nothing", header: "bench_nothing.h"}
  S841: {call: "bench::Nothing", header: "bench_nothing.h"}
  S842: {call: "bench::Nothing", header: "bench_nothing.h"}
  S843: {call: "bench::Nothing", header: "bench_nothing.h"}
  S844: {call: "bench::Nothing", header: "bench_nothing.h"}
  S845: {call: "bench::Nothing", header: "bench_nothing.h"}
  S846: {call: "bench::Nothing", header: "bench_nothing.h"}
  S847: {call: "bench::Nothing", header: "bench_nothing.h"}
  S848: {call: "bench::Nothing", header: "bench_nothing.h"}
  S849: {call: "bench::Nothing", header: "bench_nothing.h"}
  S850: {call: "bench::Nothing", header: "bench_nothing.h"}
  S851: {call: "bench::Nothing", header: "bench_nothing.h"}
  S852: {call: "bench::Nothing", header: "bench_nothing.h"}
  S853: {call: "bench::Nothing", header: "bench_nothing.h"}
  S854: {call: "bench::Nothing", header: "bench_nothing.h"}
  S855: {call: "bench::Nothing", header: "bench_nothing.h"}
  S856: {call: "bench::Nothing", header: "bench_nothing.h"}
  S857: {call: "bench::Nothing", header: "bench_nothing.h"}
  S858: {call: "bench::Nothing", header: "bench_nothing.h"}
  S859: {call: "bench::Nothing", header: "bench_nothing.h"}
  S860: {call: "bench::Nothing", header: "bench_nothing.h"}
  S861: {call: "bench::Nothing", header: "bench_nothing.h"}
  S862: {call: "bench::Nothing", header: "bench_nothing.h"}
  S863: {call: "bench::Nothing", header: "bench_nothing.h"}
  S864: {call: "bench::Nothing", header: "bench_nothing.h"}
  S865: {call: "bench::Nothing", header: "bench_nothing.h"}
  S866: {call: "bench::Nothing", header: "bench_nothing.h"}
  S867: {call: "bench::Nothing", header: "bench_nothing.h"}
  S868: {call: "bench::Nothing", header: "bench_nothing.h"}
  S869: {call: "bench::Nothing", header: "bench_nothing.h"}
  S870: {call: "bench::Nothing", header: "bench_nothing.h"}
  S871: {call: "bench::Nothing", header: "bench_nothing.h"}
  S872: {call: "bench::Nothing", header: "bench_nothing.h"}
  S873: {call: "bench::Nothing", header: "bench_nothing.h"}
  S874: {call: "bench::Nothing", header: "bench_nothing.h"}
  S875: {call: "bench::Nothing", header: "bench_nothing.h"}
  S876: {call: "bench::Nothing", header: "bench_nothing.h"}
  S877: {call: "bench::Nothing", header: "bench_nothing.h"}
  S878: {call: "bench::Nothing", header: "bench_nothing.h"}
  S879: {call: "bench::Nothing", header: "bench_nothing.h"}
  S880: {call: "bench::Nothing", header: "bench_nothing.h"}
  S881: {call: "bench::Nothing", header: "bench_nothing.h"}
  S882: {call: "bench::Nothing", header: "bench_nothing.h"}
  S883: {call: "bench::Nothing", header: "bench_nothing.h"}
  S884: {call: "bench::Nothing", header: "bench_nothing.h"}
  S885: {call: "bench::Nothing", header: "bench_nothing.h"}
  S886: {call: "bench::Nothing", header: "bench_nothing.h"}
  S887: {call: "bench::Nothing", header: "bench_nothing.h"}
  S888: {call: "bench::Nothing", header: "bench_nothing.h"}
  S889: {call: "bench::Nothing", header: "bench_nothing.h"}
  S890: {call: "bench::Nothing", header: "bench_nothing.h"}
  S891: {call: "bench::Nothing", header: "bench_nothing.h"}
  S892: {call: "bench::Nothing", header: "bench_nothing.h"}
  S893: {call: "bench::Nothing", header: "bench_nothing.h"}
  S894: {call: "bench::Nothing", header: "bench_nothing.h"}
  S895: {call: "bench::Nothing", header: "bench_nothing.h"}
  S896: {call: "bench::Nothing", header: "bench_nothing.h"}
  S897: {call: "bench::Nothing", header: "bench_nothing.h"}
  S898: {call: "bench::Nothing", header: "bench_nothing.h"}
  S899: {call: "bench::Nothing", header: "bench_nothing.h"}
  S900: {call: "bench::Nothing", header: "bench_nothing.h"}
  S901: {call: "bench::Nothing", header: "bench_nothing.h"}
  S902: {call: "bench::Nothing", header: "bench_nothing.h"}
  S903: {call: "bench::Nothing", header: "bench_nothing.h"}
  S904: {call: "bench::Nothing", header: "bench_nothing.h"}
  S905: {call: "bench::Nothing", header: "bench_nothing.h"}
  S906: {call: "bench::Nothing", header: "bench_nothing.h"}
  S907: {call: "bench::Nothing", header: "bench_nothing.h"}
  S908: {call: "bench::Nothing", header: "bench_nothing.h"}
  S909: {call: "bench::Nothing", header: "bench_nothing.h"}
  S910: {call: "bench::Nothing", header: "bench_nothing.h"}
  S911: {call: "bench::Nothing", header: "bench_nothing.h"}
  S912: {call: "bench::Nothing", header: "bench_nothing.h"}
  S913: {call: "bench::Nothing", header: "bench_nothing.h"}
  S914: {call: "bench::Nothing", header: "bench_nothing.h"}
  S915: {call: "bench::Nothing", header: "bench_nothing.h"}
  S916: {call: "bench::Nothing", header: "bench_nothing.h"}
  S917: {call: "bench::Nothing", header: "bench_nothing.h"}
  S918: {call: "bench::Nothing", header: "bench_nothing.h"}
  S919: {call: "bench::Nothing", header: "bench_nothing.h"}
  S920: {call: "bench::Nothing", header: "bench_nothing.h"}
  S921: {call: "bench::Nothing", header: "bench_nothing.h"}
  S922: {call: "bench::Nothing", header: "bench_nothing.h"}
  S923: {call: "bench::Nothing", header: "bench_nothing.h"}
  S924: {call: "bench::Nothing", header: "bench_nothing.h"}
  S925: {call: "bench::Nothing", header: "bench_nothing.h"}
  S926: {call: "bench::Nothing", header: "bench_nothing.h"}
  S927: {call: "bench::Nothing", header: "bench_nothing.h"}
  S928: {call: "bench::Nothing", header: "bench_nothing.h"}
  S929: {call: "bench::Nothing", header: "bench_nothing.h"}
  S930: {call: "bench::Nothing", header: "bench_nothing.h"}
  S931: {call: "bench::Nothing", header: "bench_nothing.h"}
  S932: {call: "bench::Nothing", header: "bench_nothing.h"}
  S933: {call: "bench::Nothing", header: "bench_nothing.h"}
  S934: {call: "bench::Nothing", header: "bench_nothing.h"}
  S935: {call: "bench::Nothing", header: "bench_nothing.h"}
  S936: {call: "bench::Nothing", header: "bench_nothing.h"}
  S937: {call: "bench::Nothing", header: "bench_nothing.h"}
  S938: {call: "bench::Nothing", header: "bench_nothing.h"}
  S939: {call: "bench::Nothing", header: "bench_nothing.h"}
  S940: {call: "bench::Nothing", header: "bench_nothing.h"}
  S941: {call: "bench::Nothing", header: "bench_nothing.h"}
  S942: {call: "bench::Nothing", header: "bench_nothing.h"}
  S943: {call: "bench::Nothing", header: "bench_nothing.h"}
  S944: {call: "bench::Nothing", header: "bench_nothing.h"}
  S945: {call: "bench::Nothing", header: "bench_nothing.h"}
  S946: {call: "bench::Nothing", header: "bench_nothing.h"}
  S947: {call: "bench::Nothing", header: "bench_nothing.h"}
  S948: {call: "bench::Nothing", header: "bench_nothing.h"}
  S949: {call: "bench::Nothing", header: "bench_nothing.h"}
  S950: {call: "bench::Nothing", header: "bench_nothing.h"}
  S951: {call: "bench::Nothing", header: "bench_nothing.h"}
  S952: {call: "bench::Nothing", header: "bench_nothing.h"}
  S953: {call: "bench::Nothing", header: "bench_nothing.h"}
  S954: {call: "bench::Nothing", header: "bench_nothing.h"}
  S955: {call: "bench::Nothing", header: "bench_nothing.h"}
  S956: {call: "bench::Nothing", header: "bench_nothing.h"}
  S957: {call: "bench::Nothing", header: "bench_nothing.h"}
  S958: {call: "bench::Nothing", header: "bench_nothing.h"}
  S959: {call: "bench::Nothing", header: "bench_nothing.h"}
  S960: {call: "bench::Nothing", header: "bench_nothing.h"}
  S961: {call: "bench::Nothing", header: "bench_nothing.h"}
  S962: {call: "bench::Nothing", header: "bench_nothing.h"}
  S963: {call: "bench::Nothing", header: "bench_nothing.h"}
  S964: {call: "bench::Nothing", header: "bench_nothing.h"}
  S965: {call: "bench::Nothing", header: "bench_nothing.h"}
  S966: {call: "bench::Nothing", header: "bench_nothing.h"}
  S967: {call: "bench::Nothing", header: "bench_nothing.h"}
  S968: {call: "bench::Nothing", header: "bench_nothing.h"}
  S969: {call: "bench::Nothing", header: "bench_nothing.h"}
  S970: {call: "bench::Nothing", header: "bench_nothing.h"}
  S971: {call: "bench::Nothing", header: "bench_nothing.h"}
  S972: {call: "bench::Nothing", header: "bench_nothing.h"}
  S973: {call: "bench::Nothing", header: "bench_nothing.h"}
  S974: {call: "bench::Nothing", header: "bench_nothing.h"}
  S975: {call: "bench::Nothing", header: "bench_nothing.h"}
  S976: {call: "bench::Nothing", header: "bench_nothing.h"}
  S977: {call: "bench::Nothing", header: "bench_nothing.h"}
  S978: {call: "bench::Nothing", header: "bench_nothing.h"}
  S979: {call: "bench::Nothing", header: "bench_nothing.h"}
  S980: {call: "bench::Nothing", header: "bench_nothing.h"}
  S981: {call: "bench::Nothing", header: "bench_nothing.h"}
  S982: {call: "bench::Nothing", header: "bench_nothing.h"}
  S983: {call: "bench::Nothing", header: "bench_nothing.h"}
  S984: {call: "bench::Nothing", header: "bench_nothing.h"}
  S985: {call: "bench::Nothing", header: "bench_nothing.h"}
  S986: {call: "bench::Nothing", header: "bench_nothing.h"}
  S987: {call: "bench::Nothing", header: "bench_nothing.h"}
  S988: {call: "bench::Nothing", header: "bench_nothing.h"}
  S989: {call: "bench::Nothing", header: "bench_nothing.h"}
  S990: {call: "bench::Nothing", header: "bench_nothing.h"}
  S991: {call: "bench::Nothing", header: "bench_nothing.h"}
  S992: {call: "bench::Nothing", header: "bench_nothing.h"}
  S993: {call: "bench::Nothing", header: "bench_nothing.h"}
  S994: {call: "bench::Nothing", header: "bench_nothing.h"}
  S995: {call: "bench::Nothing", header: "bench_nothing.h"}
  S996: {call: "bench::Nothing", header: "bench_nothing.h"}
  S997: {call: "bench::Nothing", header: "bench_nothing.h"}
  S998: {call: "bench::Nothing", header: "bench_nothing.h"}
  S999: {call: "bench::Nothing", header: "bench_nothing.h"}
