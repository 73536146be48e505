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
