; Bifa grid yan: 70 rules, compiled by bifa::grids::compileToClips. Do not edit.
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

; r1: grid yan, row 1 -> A1a
(defrule yan-r1
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(and (>= ?LENGX 100) (< ?LENGX 150))) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r1"))))

; r2: grid yan, row 2 -> A1a
(defrule yan-r2
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(> ?STRKN 15)) (LENGX ?LENGX&:(>= ?LENGX 150)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1a) (rule "r2"))))

; r3: grid yan, row 3 -> A1b
(defrule yan-r3
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(and (>= ?STRKN 4) (< ?STRKN 15))) (LENGX ?LENGX&:(> ?LENGX 150)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1b) (rule "r3"))))

; r4: grid yan, row 4 -> A1c
(defrule yan-r4
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(> ?LENGX 200)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1c) (rule "r4"))))

; r5: grid yan, row 5 -> A1d
(defrule yan-r5
  (segment (id ?id) (INPUT A1) (HEAD NULL) (TAIL B1B|B1T|C1H|C2H|C1B))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r5"))))

; r6: grid yan, row 6 -> A1d
(defrule yan-r6
  (segment (id ?id) (INPUT A1) (HEAD C1T) (TAIL NULL|E1B))
  =>
  (assert (conclusion (segment ?id) (style A1d) (rule "r6"))))

; r7: grid yan, row 7 -> A1e
(defrule yan-r7
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(> ?STRKN 5)) (HEAD B1H|B1B|B1T) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1e) (rule "r7"))))

; r8: grid yan, row 8 -> A1f
(defrule yan-r8
  (segment (id ?id) (INPUT A1) (HEAD B1T|F5T) (TAIL B1T))
  =>
  (assert (conclusion (segment ?id) (style A1f) (rule "r8"))))

; r9: grid yan, row 9 -> A1f
(defrule yan-r9
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(>= ?HEADY 100)) (STRKN ?STRKN&:(and (>= ?STRKN 5) (< ?STRKN 12))) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1f) (rule "r9"))))

; r10: grid yan, row 10 -> A1g
(defrule yan-r10
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(>= ?STRKN 15)) (TAIL B1H) (BEFORE1 B1|F5) (NEXT1 B1))
  =>
  (assert (conclusion (segment ?id) (style A1g) (rule "r10"))))

; r11: grid yan, row 11 -> A1g
(defrule yan-r11
  (segment (id ?id) (INPUT A1) (LENGX ?LENGX&:(< ?LENGX 50)))
  =>
  (assert (conclusion (segment ?id) (style A1g) (rule "r11"))))

; r12: grid yan, row 12 -> A1h
(defrule yan-r12
  (segment (id ?id) (INPUT A1) (BEFORE1 A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style A1h) (rule "r12"))))

; r13: grid yan, row 13 -> A1i
(defrule yan-r13
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(< ?HEADY 100)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1i) (rule "r13"))))

; r14: grid yan, row 14 -> A1i
(defrule yan-r14
  (segment (id ?id) (INPUT A1) (HEADY ?HEADY&:(>= ?HEADY 100)) (STRKN ?STRKN&:(>= ?STRKN 12)) (LENGX ?LENGX&:(and (>= ?LENGX 50) (< ?LENGX 100))) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style A1i) (rule "r14"))))

; r15: grid yan, row 15 -> A1j
(defrule yan-r15
  (segment (id ?id) (INPUT A1) (STRKN ?STRKN&:(< ?STRKN 15)) (TAIL B1H) (BEFORE1 B1|F5) (NEXT1 B1))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r15"))))

; r16: grid yan, row 16 -> A1j
(defrule yan-r16
  (segment (id ?id) (INPUT A1) (HEAD B1H|B1T))
  =>
  (assert (conclusion (segment ?id) (style A1j) (rule "r16"))))

; r17: grid yan, row 17 -> A1k
(defrule yan-r17
  (segment (id ?id) (INPUT A1) (BEFORE1 C1) (NEXT1 C1))
  =>
  (assert (conclusion (segment ?id) (style A1k) (rule "r17"))))

; r18: grid yan, row 18 -> B1a
(defrule yan-r18
  (segment (id ?id) (INPUT B1) (HEADX ?HEADX&:(or (>= ?HEADX 250) (< ?HEADX 150))) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)) (BEFORE1 ~C1) (NEXT1 ~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r18"))))

; r19: grid yan, row 19 -> B1a
(defrule yan-r19
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(and (>= ?LENGY 133) (< ?LENGY 200))) (HEAD ~A1T) (TAIL ~A1T) (BEFORE1 ~C1&~C2) (NEXT1 ~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r19"))))

; r20: grid yan, row 20 -> B1a
(defrule yan-r20
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 133)) (HEAD NULL) (TAIL NULL))
  =>
  (assert (conclusion (segment ?id) (style B1a) (rule "r20"))))

; r21: grid yan, row 21 -> B1b
(defrule yan-r21
  (segment (id ?id) (INPUT B1) (HEADX ?HEADX&:(and (>= ?HEADX 150) (< ?HEADX 250))) (LENGY ?LENGY&:(>= ?LENGY 200)) (NEXT1 ~F3))
  =>
  (assert (conclusion (segment ?id) (style B1b) (rule "r21"))))

; r22: grid yan, row 22 -> B1b
(defrule yan-r22
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1b) (rule "r22"))))

; r23: grid yan, row 23 -> B1c
(defrule yan-r23
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 133)) (HEAD NULL) (TAIL ~A1H) (NEXT2 ~B1))
  =>
  (assert (conclusion (segment ?id) (style B1c) (rule "r23"))))

; r24: grid yan, row 24 -> B1d
(defrule yan-r24
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(>= ?LENGY 133)) (BEFORE1 C1|C2))
  =>
  (assert (conclusion (segment ?id) (style B1d) (rule "r24"))))

; r25: grid yan, row 25 -> B1e
(defrule yan-r25
  (segment (id ?id) (INPUT B1) (TAIL A1H|A1B) (NEXT1 A1) (NEXT2 B1))
  =>
  (assert (conclusion (segment ?id) (style B1e) (rule "r25"))))

; r26: grid yan, row 26 -> B1f
(defrule yan-r26
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 120)) (HEAD A1T) (TAIL A1T|A1B))
  =>
  (assert (conclusion (segment ?id) (style B1f) (rule "r26"))))

; r27: grid yan, row 27 -> B1g
(defrule yan-r27
  (segment (id ?id) (INPUT B1) (NEXT1 F3))
  =>
  (assert (conclusion (segment ?id) (style B1g) (rule "r27"))))

; r28: grid yan, row 28 -> B1g
(defrule yan-r28
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN) (NTH ?NTH) (LENGY ?LENGY&:(and (>= ?LENGY 133) (< ?LENGY 200))))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1g) (rule "r28"))))

; r29: grid yan, row 29 -> B1g
(defrule yan-r29
  (segment (id ?id) (INPUT B1) (STRKN ?STRKN&:(> ?STRKN 10)) (NTH ?NTH) (LENGY ?LENGY&:(>= ?LENGY 200)))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style B1g) (rule "r29"))))

; r30: grid yan, row 30 -> B1h
(defrule yan-r30
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(< ?LENGY 133)) (HEAD ~NULL&~A1T) (TAIL ~NULL&~A1H&~A1T))
  =>
  (assert (conclusion (segment ?id) (style B1h) (rule "r30"))))

; r31: grid yan, row 31 -> B1i
(defrule yan-r31
  (segment (id ?id) (INPUT B1) (LENGY ?LENGY&:(>= ?LENGY 120)) (HEAD A1T) (TAIL A1T))
  =>
  (assert (conclusion (segment ?id) (style B1i) (rule "r31"))))

; r32: grid yan, row 32 -> B1j
(defrule yan-r32
  (segment (id ?id) (INPUT B1) (BEFORE1 A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style B1j) (rule "r32"))))

; r33: grid yan, row 33 -> C1a
(defrule yan-r33
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(>= ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)))
  =>
  (assert (conclusion (segment ?id) (style C1a) (rule "r33"))))

; r34: grid yan, row 34 -> C1a
(defrule yan-r34
  (segment (id ?id) (INPUT C1) (HEADX ?HEADX&:(< ?HEADX 200)) (STRKN ?STRKN&:(>= ?STRKN 12)) (BEFORE1 E1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1a) (rule "r34"))))

; r35: grid yan, row 35 -> C1b
(defrule yan-r35
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(< ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 ~A1) (NEXT1 ~A1))
  =>
  (assert (conclusion (segment ?id) (style C1b) (rule "r35"))))

; r36: grid yan, row 36 -> C1c
(defrule yan-r36
  (segment (id ?id) (INPUT C1) (STRKN ?STRKN&:(>= ?STRKN 12)) (NEXT1 B1) (NEXT2 E1))
  =>
  (assert (conclusion (segment ?id) (style C1c) (rule "r36"))))

; r37: grid yan, row 37 -> C1d
(defrule yan-r37
  (segment (id ?id) (INPUT C1) (STRKN ?STRKN&:(>= ?STRKN 12)) (NEXT1 ~A1) (NEXT2 ~B1))
  =>
  (assert (conclusion (segment ?id) (style C1d) (rule "r37"))))

; r38: grid yan, row 38 -> C1e
(defrule yan-r38
  (segment (id ?id) (INPUT C1) (STRKN ?STRKN&:(>= ?STRKN 12)) (NEXT1 A1) (NEXT2 B1))
  =>
  (assert (conclusion (segment ?id) (style C1e) (rule "r38"))))

; r39: grid yan, row 39 -> C1f
(defrule yan-r39
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(< ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 A1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1f) (rule "r39"))))

; r40: grid yan, row 40 -> C1f
(defrule yan-r40
  (segment (id ?id) (INPUT C1) (TAILY ?TAILY&:(> ?TAILY 230)) (STRKN ?STRKN&:(< ?STRKN 12)) (BEFORE1 A1) (NEXT1 F3))
  =>
  (assert (conclusion (segment ?id) (style C1f) (rule "r40"))))

; r41: grid yan, row 41 -> C1g
(defrule yan-r41
  (segment (id ?id) (INPUT C1) (HEADX ?HEADX&:(>= ?HEADX 200)) (STRKN ?STRKN&:(>= ?STRKN 12)) (BEFORE1 E1) (NEXT1 A1))
  =>
  (assert (conclusion (segment ?id) (style C1g) (rule "r41"))))

; r42: grid yan, row 42 -> C2a
(defrule yan-r42
  (segment (id ?id) (INPUT C2))
  =>
  (assert (conclusion (segment ?id) (style C2a) (rule "r42"))))

; r43: grid yan, row 43 -> C3a
(defrule yan-r43
  (segment (id ?id) (INPUT C3))
  =>
  (assert (conclusion (segment ?id) (style C3a) (rule "r43"))))

; r44: grid yan, row 44 -> C3b
(defrule yan-r44
  (segment (id ?id) (INPUT C3) (STRKN ?STRKN&:(= ?STRKN 5)))
  =>
  (assert (conclusion (segment ?id) (style C3b) (rule "r44"))))

; r45: grid yan, row 45 -> D1a
(defrule yan-r45
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN&:(>= ?STRKN 2)) (NTH ?NTH) (LENGX ?LENGX&:(>= ?LENGX 155)) (HEAD ~NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1a) (rule "r45"))))

; r46: grid yan, row 46 -> D1b
(defrule yan-r46
  (segment (id ?id) (INPUT D1) (HEADY ?HEADY&:(< ?HEADY 200)) (STRKN ?STRKN) (NTH ?NTH) (HEAD NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1b) (rule "r46"))))

; r47: grid yan, row 47 -> D1c
(defrule yan-r47
  (segment (id ?id) (INPUT D1) (HEADY ?HEADY&:(>= ?HEADY 200)) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH) (HEAD NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1c) (rule "r47"))))

; r48: grid yan, row 48 -> D1d
(defrule yan-r48
  (segment (id ?id) (INPUT D1) (HEADY ?HEADY&:(>= ?HEADY 200)) (STRKN ?STRKN&:(>= ?STRKN 10)) (NTH ?NTH) (HEAD NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1d) (rule "r48"))))

; r49: grid yan, row 49 -> D1e
(defrule yan-r49
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (LENGX ?LENGX&:(< ?LENGX 155)) (HEAD ~NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1e) (rule "r49"))))

; r50: grid yan, row 50 -> D1f
(defrule yan-r50
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (HEAD ~C1T&~C2T) (NEXT1 ~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1f) (rule "r50"))))

; r51: grid yan, row 51 -> D1g
(defrule yan-r51
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (HEAD C1T|C2T) (NEXT1 ~F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1g) (rule "r51"))))

; r52: grid yan, row 52 -> D1h
(defrule yan-r52
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (BEFORE1 C1) (NEXT1 F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1h) (rule "r52"))))

; r53: grid yan, row 53 -> D1i
(defrule yan-r53
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (BEFORE1 E2) (NEXT1 F3))
  (test (<> ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1i) (rule "r53"))))

; r54: grid yan, row 54 -> D1j
(defrule yan-r54
  (segment (id ?id) (INPUT D1) (STRKN ?STRKN) (NTH ?NTH) (LENGX ?LENGX&:(>= ?LENGX 155)) (HEAD ~NULL))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style D1j) (rule "r54"))))

; r55: grid yan, row 55 -> E1a
(defrule yan-r55
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN&:(>= ?STRKN 10)) (NTH ?NTH&:(= ?NTH 1)))
  =>
  (assert (conclusion (segment ?id) (style E1a) (rule "r55"))))

; r56: grid yan, row 56 -> E1b
(defrule yan-r56
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN) (NTH ?NTH))
  (test (and (<> ?NTH 1) (<> ?NTH ?STRKN)))
  =>
  (assert (conclusion (segment ?id) (style E1b) (rule "r56"))))

; r57: grid yan, row 57 -> E1c
(defrule yan-r57
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN&:(< ?STRKN 10)) (NTH ?NTH&:(= ?NTH 1)))
  =>
  (assert (conclusion (segment ?id) (style E1c) (rule "r57"))))

; r58: grid yan, row 58 -> E1c
(defrule yan-r58
  (segment (id ?id) (INPUT E1) (STRKN ?STRKN) (NTH ?NTH))
  (test (= ?NTH ?STRKN))
  =>
  (assert (conclusion (segment ?id) (style E1c) (rule "r58"))))

; r59: grid yan, row 59 -> B2a
(defrule yan-r59
  (segment (id ?id) (INPUT B2))
  =>
  (assert (conclusion (segment ?id) (style B2a) (rule "r59"))))

; r60: grid yan, row 60 -> E2a
(defrule yan-r60
  (segment (id ?id) (INPUT E2))
  =>
  (assert (conclusion (segment ?id) (style E2a) (rule "r60"))))

; r61: grid yan, row 61 -> E3a
(defrule yan-r61
  (segment (id ?id) (INPUT E3))
  =>
  (assert (conclusion (segment ?id) (style E3a) (rule "r61"))))

; r62: grid yan, row 62 -> E4a
(defrule yan-r62
  (segment (id ?id) (INPUT E4))
  =>
  (assert (conclusion (segment ?id) (style E4a) (rule "r62"))))

; r63: grid yan, row 63 -> F1a
(defrule yan-r63
  (segment (id ?id) (INPUT F1))
  =>
  (assert (conclusion (segment ?id) (style F1a) (rule "r63"))))

; r64: grid yan, row 64 -> F2a
(defrule yan-r64
  (segment (id ?id) (INPUT F2))
  =>
  (assert (conclusion (segment ?id) (style F2a) (rule "r64"))))

; r65: grid yan, row 65 -> F3a
(defrule yan-r65
  (segment (id ?id) (INPUT F3))
  =>
  (assert (conclusion (segment ?id) (style F3a) (rule "r65"))))

; r66: grid yan, row 66 -> F4a
(defrule yan-r66
  (segment (id ?id) (INPUT F4))
  =>
  (assert (conclusion (segment ?id) (style F4a) (rule "r66"))))

; r67: grid yan, row 67 -> F5a
(defrule yan-r67
  (segment (id ?id) (INPUT F5))
  =>
  (assert (conclusion (segment ?id) (style F5a) (rule "r67"))))

; r68: grid yan, row 68 -> G1a
(defrule yan-r68
  (segment (id ?id) (INPUT G1))
  =>
  (assert (conclusion (segment ?id) (style G1a) (rule "r68"))))

; r69: grid yan, row 69 -> H1a
(defrule yan-r69
  (segment (id ?id) (INPUT H1) (STRKN ?STRKN&:(< ?STRKN 10)))
  =>
  (assert (conclusion (segment ?id) (style H1a) (rule "r69"))))

; r70: grid yan, row 70 -> H1b
(defrule yan-r70
  (segment (id ?id) (INPUT H1) (STRKN ?STRKN&:(>= ?STRKN 10)))
  =>
  (assert (conclusion (segment ?id) (style H1b) (rule "r70"))))
