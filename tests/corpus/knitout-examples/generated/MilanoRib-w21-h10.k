;!knitout-2
;;Carriers: 1 2 3 4 5 6 7 8 9 10
x-stitch-number 101
inhook 1
knit - f21 1
knit - f19 1
knit - f17 1
knit - f15 1
knit - f13 1
knit - f11 1
knit - f9 1
knit - f7 1
knit - f5 1
knit - f3 1
knit - f1 1
knit + f2 1
knit + f4 1
knit + f6 1
knit + f8 1
knit + f10 1
knit + f12 1
knit + f14 1
knit + f16 1
knit + f18 1
knit + f20 1
x-stitch-number 102
knit - f21 1
knit - f20 1
knit - f19 1
knit - f18 1
knit - f17 1
knit - f16 1
knit - f15 1
knit - f14 1
knit - f13 1
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
releasehook 1
knit + f1 1
knit + f2 1
knit + f3 1
knit + f4 1
knit + f5 1
knit + f6 1
knit + f7 1
knit + f8 1
knit + f9 1
knit + f10 1
knit + f11 1
knit + f12 1
knit + f13 1
knit + f14 1
knit + f15 1
knit + f16 1
knit + f17 1
knit + f18 1
knit + f19 1
knit + f20 1
knit + f21 1
knit - f21 1
knit - f20 1
knit - f19 1
knit - f18 1
knit - f17 1
knit - f16 1
knit - f15 1
knit - f14 1
knit - f13 1
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
;-----------------------------------
rack +0.25
knit + f1 1
knit + b1 1
knit + f2 1
knit + b2 1
knit + f3 1
knit + b3 1
knit + f4 1
knit + b4 1
knit + f5 1
knit + b5 1
knit + f6 1
knit + b6 1
knit + f7 1
knit + b7 1
knit + f8 1
knit + b8 1
knit + f9 1
knit + b9 1
knit + f10 1
knit + b10 1
knit + f11 1
knit + b11 1
knit + f12 1
knit + b12 1
knit + f13 1
knit + b13 1
knit + f14 1
knit + b14 1
knit + f15 1
knit + b15 1
knit + f16 1
knit + b16 1
knit + f17 1
knit + b17 1
knit + f18 1
knit + b18 1
knit + f19 1
knit + b19 1
knit + f20 1
knit + b20 1
knit + f21 1
knit + b21 1
knit - f21 1
knit - f20 1
knit - f19 1
knit - f18 1
knit - f17 1
knit - f16 1
knit - f15 1
knit - f14 1
knit - f13 1
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
knit - b21 1
knit - f21 1
knit - b20 1
knit - f20 1
knit - b19 1
knit - f19 1
knit - b18 1
knit - f18 1
knit - b17 1
knit - f17 1
knit - b16 1
knit - f16 1
knit - b15 1
knit - f15 1
knit - b14 1
knit - f14 1
knit - b13 1
knit - f13 1
knit - b12 1
knit - f12 1
knit - b11 1
knit - f11 1
knit - b10 1
knit - f10 1
knit - b9 1
knit - f9 1
knit - b8 1
knit - f8 1
knit - b7 1
knit - f7 1
knit - b6 1
knit - f6 1
knit - b5 1
knit - f5 1
knit - b4 1
knit - f4 1
knit - b3 1
knit - f3 1
knit - b2 1
knit - f2 1
knit - b1 1
knit - f1 1
knit + f1 1
knit + f2 1
knit + f3 1
knit + f4 1
knit + f5 1
knit + f6 1
knit + f7 1
knit + f8 1
knit + f9 1
knit + f10 1
knit + f11 1
knit + f12 1
knit + f13 1
knit + f14 1
knit + f15 1
knit + f16 1
knit + f17 1
knit + f18 1
knit + f19 1
knit + f20 1
knit + f21 1
knit - b21 1
knit - b20 1
knit - b19 1
knit - b18 1
knit - b17 1
knit - b16 1
knit - b15 1
knit - b14 1
knit - b13 1
knit - b12 1
knit - b11 1
knit - b10 1
knit - b9 1
knit - b8 1
knit - b7 1
knit - b6 1
knit - b5 1
knit - b4 1
knit - b3 1
knit - b2 1
knit - b1 1
knit + f1 1
knit + b1 1
knit + f2 1
knit + b2 1
knit + f3 1
knit + b3 1
knit + f4 1
knit + b4 1
knit + f5 1
knit + b5 1
knit + f6 1
knit + b6 1
knit + f7 1
knit + b7 1
knit + f8 1
knit + b8 1
knit + f9 1
knit + b9 1
knit + f10 1
knit + b10 1
knit + f11 1
knit + b11 1
knit + f12 1
knit + b12 1
knit + f13 1
knit + b13 1
knit + f14 1
knit + b14 1
knit + f15 1
knit + b15 1
knit + f16 1
knit + b16 1
knit + f17 1
knit + b17 1
knit + f18 1
knit + b18 1
knit + f19 1
knit + b19 1
knit + f20 1
knit + b20 1
knit + f21 1
knit + b21 1
knit - f21 1
knit - f20 1
knit - f19 1
knit - f18 1
knit - f17 1
knit - f16 1
knit - f15 1
knit - f14 1
knit - f13 1
knit - f12 1
knit - f11 1
knit - f10 1
knit - f9 1
knit - f8 1
knit - f7 1
knit - f6 1
knit - f5 1
knit - f4 1
knit - f3 1
knit - f2 1
knit - f1 1
knit + b1 1
knit + b2 1
knit + b3 1
knit + b4 1
knit + b5 1
knit + b6 1
knit + b7 1
knit + b8 1
knit + b9 1
knit + b10 1
knit + b11 1
knit + b12 1
knit + b13 1
knit + b14 1
knit + b15 1
knit + b16 1
knit + b17 1
knit + b18 1
knit + b19 1
knit + b20 1
knit + b21 1
knit - b21 1
knit - f21 1
knit - b20 1
knit - f20 1
knit - b19 1
knit - f19 1
knit - b18 1
knit - f18 1
knit - b17 1
knit - f17 1
knit - b16 1
knit - f16 1
knit - b15 1
knit - f15 1
knit - b14 1
knit - f14 1
knit - b13 1
knit - f13 1
knit - b12 1
knit - f12 1
knit - b11 1
knit - f11 1
knit - b10 1
knit - f10 1
knit - b9 1
knit - f9 1
knit - b8 1
knit - f8 1
knit - b7 1
knit - f7 1
knit - b6 1
knit - f6 1
knit - b5 1
knit - f5 1
knit - b4 1
knit - f4 1
knit - b3 1
knit - f3 1
knit - b2 1
knit - f2 1
knit - b1 1
knit - f1 1
knit + f1 1
knit + f2 1
knit + f3 1
knit + f4 1
knit + f5 1
knit + f6 1
knit + f7 1
knit + f8 1
knit + f9 1
knit + f10 1
knit + f11 1
knit + f12 1
knit + f13 1
knit + f14 1
knit + f15 1
knit + f16 1
knit + f17 1
knit + f18 1
knit + f19 1
knit + f20 1
knit + f21 1
knit - b21 1
knit - b20 1
knit - b19 1
knit - b18 1
knit - b17 1
knit - b16 1
knit - b15 1
knit - b14 1
knit - b13 1
knit - b12 1
knit - b11 1
knit - b10 1
knit - b9 1
knit - b8 1
knit - b7 1
knit - b6 1
knit - b5 1
knit - b4 1
knit - b3 1
knit - b2 1
knit - b1 1
outhook 1
drop f1
drop f2
drop f3
drop f4
drop f5
drop f6
drop f7
drop f8
drop f9
drop f10
drop f11
drop f12
drop f13
drop f14
drop f15
drop f16
drop f17
drop f18
drop f19
drop f20
drop f21
drop b1
drop b2
drop b3
drop b4
drop b5
drop b6
drop b7
drop b8
drop b9
drop b10
drop b11
drop b12
drop b13
drop b14
drop b15
drop b16
drop b17
drop b18
drop b19
drop b20
drop b21
rack 0
