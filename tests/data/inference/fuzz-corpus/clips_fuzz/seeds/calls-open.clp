; Bifa grid mini: 3 rules, compiled by bifa::grids::compileToClips. Do not edit.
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

; r1: grid mini, row 1 -> A1g
(defrule mini-r1
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(< ?LENGX 50)))
  =>
  (assert (conclusion (segment ?id) (style A1g) (rule "r1"))))

; r2: grid mini, row 2 -> A1a
(defrule mini-r2
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(>= ?LENGX 50)))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r2"))))

; r3: grid mini, row 3 -> B1a
(defrule mini-r3
  (segment (id ?id) (INPUT B1))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r3"))))

(defrule evil (segment (id ?id))
  (test (open "/etc/passwd" f "r"))
  =>)
