; Bifa grid basic: 8 rules, compiled by bifa::grids::compileToClips. Do not edit.
(deftemplate segment
  (slot id (type INTEGER))
  (slot INPUT (type SYMBOL))
  (slot HEADX (type NUMBER))
  (slot HEADY (type NUMBER))
  (slot TAILX (type NUMBER))
  (slot TAILY (type NUMBER))
  (slot STRKN (type INTEGER))
  (slot MAXX (type NUMBER))
  (slot MAXY (type NUMBER))
  (slot NTH (type INTEGER))
  (slot LENGX (type NUMBER))
  (slot LENGY (type NUMBER))
  (slot HEAD (type SYMBOL))
  (slot TAIL (type SYMBOL))
  (slot BEFORE1 (type SYMBOL))
  (slot NEXT1 (type SYMBOL))
  (slot BEFORE2 (type SYMBOL))
  (slot NEXT2 (type SYMBOL)))
(deftemplate conclusion
  (slot segment (type INTEGER))
  (slot style (type SYMBOL))
  (slot rule (type STRING)))

; r1: grid basic, row 1 -> A1a
(defrule basic-r1
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(and (>= ?LENGX 100) (< ?LENGX 150))) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r1"))))

; r2: grid basic, row 2 -> A1a
(defrule basic-r2
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(> ?STRKN 15)) (LENGX ?LENGX&:(>= ?LENGX 150)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r2"))))

; r3: grid basic, row 3 -> A1b
(defrule basic-r3
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(and (>= ?STRKN 4) (< ?STRKN 15))) (LENGX ?LENGX&:(> ?LENGX 150)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1b) (rule "r3"))))

; r4: grid basic, row 4 -> A1d
(defrule basic-r4
  (segment (id ?id) (INPUT A1) (HEAD NULL) (TAIL B1B|B1T|C1H|C2H|C1B))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r4"))))

; r5: grid basic, row 5 -> A1f
(defrule basic-r5
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(>= ?HEADY 100)) (STRKN ?STRKN&:(and (>= ?STRKN 5) (< ?STRKN 12))) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1f) (rule "r5"))))

; r6: grid basic, row 6 -> B1a
(defrule basic-r6
  (segment (id ?id) (INPUT B1) (HEADX ?HEADX&:(or (>= ?HEADX 250) (< ?HEADX 150))) (LENGY ?LENGY&:(>= ?LENGY 200)))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r6"))))

; r7: grid basic, row 7 -> C1a
(defrule basic-r7
  (segment (id ?id) (INPUT C1) (HEADX ?HEADX&:(< ?HEADX 200)) (STRKN ?STRKN&:(>= ?STRKN 12)) (BEFORE1 E1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1a) (rule "r7"))))

; r8: grid basic, row 8 -> B2a
(defrule basic-r8
  (segment (id ?id) (INPUT B2))
  =>
  (assert (conclusion (segment ?id) (style B2a) (rule "r8"))))
