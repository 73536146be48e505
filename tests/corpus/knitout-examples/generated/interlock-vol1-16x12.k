;!knitout-2
;;Machine: SWGN2
;;Carriers: 1 2 3 4 5 6 7 8 9 10
inhook 3
x-stitch-number 102
knit - f16 3
knit - b15 3
knit - f14 3
knit - b13 3
knit - f12 3
knit - b11 3
knit - f10 3
knit - b9 3
knit - f8 3
knit - b7 3
knit - f6 3
knit - b5 3
knit - f4 3
knit - b3 3
knit - f2 3
knit + f1 3
knit + b2 3
knit + f3 3
knit + b4 3
knit + f5 3
knit + b6 3
knit + f7 3
knit + b8 3
knit + f9 3
knit + b10 3
knit + f11 3
knit + b12 3
knit + f13 3
knit + b14 3
knit + f15 3
knit + b16 3
releasehook 3
knit - f16 3
knit - b15 3
knit - f14 3
knit - b13 3
knit - f12 3
knit - b11 3
knit - f10 3
knit - b9 3
knit - f8 3
knit - b7 3
knit - f6 3
knit - b5 3
knit - f4 3
knit - b3 3
knit - f2 3
knit - b1 3
knit + f1 3
knit + b2 3
knit + f3 3
knit + b4 3
knit + f5 3
knit + b6 3
knit + f7 3
knit + b8 3
knit + f9 3
knit + b10 3
knit + f11 3
knit + b12 3
knit + f13 3
knit + b14 3
knit + f15 3
knit + b16 3
knit - f16 3
knit - b15 3
knit - f14 3
knit - b13 3
knit - f12 3
knit - b11 3
knit - f10 3
knit - b9 3
knit - f8 3
knit - b7 3
knit - f6 3
knit - b5 3
knit - f4 3
knit - b3 3
knit - f2 3
knit - b1 3
knit + f1 3
knit + b2 3
knit + f3 3
knit + b4 3
knit + f5 3
knit + b6 3
knit + f7 3
knit + b8 3
knit + f9 3
knit + b10 3
knit + f11 3
knit + b12 3
knit + f13 3
knit + b14 3
knit + f15 3
knit + b16 3
knit - f16 3
knit - b15 3
knit - f14 3
knit - b13 3
knit - f12 3
knit - b11 3
knit - f10 3
knit - b9 3
knit - f8 3
knit - b7 3
knit - f6 3
knit - b5 3
knit - f4 3
knit - b3 3
knit - f2 3
knit - b1 3
knit + f1 3
knit + b2 3
knit + f3 3
knit + b4 3
knit + f5 3
knit + b6 3
knit + f7 3
knit + b8 3
knit + f9 3
knit + b10 3
knit + f11 3
knit + b12 3
knit + f13 3
knit + b14 3
knit + f15 3
knit + b16 3
knit - f16 3
knit - b15 3
knit - f14 3
knit - b13 3
knit - f12 3
knit - b11 3
knit - f10 3
knit - b9 3
knit - f8 3
knit - b7 3
knit - f6 3
knit - b5 3
knit - f4 3
knit - b3 3
knit - f2 3
knit - b1 3
knit + f1 3
knit + b2 3
knit + f3 3
knit + b4 3
knit + f5 3
knit + b6 3
knit + f7 3
knit + b8 3
knit + f9 3
knit + b10 3
knit + f11 3
knit + b12 3
knit + f13 3
knit + b14 3
knit + f15 3
knit + b16 3
knit - f16 3
knit - b15 3
knit - f14 3
knit - b13 3
knit - f12 3
knit - b11 3
knit - f10 3
knit - b9 3
knit - f8 3
knit - b7 3
knit - f6 3
knit - b5 3
knit - f4 3
knit - b3 3
knit - f2 3
knit - b1 3
knit + f1 3
knit + b2 3
knit + f3 3
knit + b4 3
knit + f5 3
knit + b6 3
knit + f7 3
knit + b8 3
knit + f9 3
knit + b10 3
knit + f11 3
knit + b12 3
knit + f13 3
knit + b14 3
knit + f15 3
knit + b16 3
knit - f16 3
knit - b15 3
knit - f14 3
knit - b13 3
knit - f12 3
knit - b11 3
knit - f10 3
knit - b9 3
knit - f8 3
knit - b7 3
knit - f6 3
knit - b5 3
knit - f4 3
knit - b3 3
knit - f2 3
knit - b1 3
outhook 3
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
