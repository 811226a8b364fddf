task: mixing-hier
teacher: arrangement-planner
first_seed: 200000
episodes: 300
jam_distance_mm: 20.0
wall_s: 239.9
mean_score: 0.8573
mean_score_jammed: 0.6924
mean_score_free: 0.8743
seeds:
- 200024
- 200036
- 200046
- 200063
- 200073
- 200074
- 200077
- 200096
- 200117
- 200125
- 200126
- 200134
- 200140
- 200146
- 200147
- 200148
- 200151
- 200157
- 200169
- 200176
- 200178
- 200179
- 200183
- 200225
- 200243
- 200266
- 200270
- 200285
episodes_detail:
- seed: 200000
  score: 0.8503
  worst_mm: 1.4
- seed: 200001
  score: 0.9017
  worst_mm: 1.6
- seed: 200002
  score: 0.8805
  worst_mm: 1.4
- seed: 200003
  score: 0.8891
  worst_mm: 1.5
- seed: 200004
  score: 0.8939
  worst_mm: 0.1
- seed: 200005
  score: 0.8982
  worst_mm: 1.3
- seed: 200006
  score: 0.8565
  worst_mm: 0.3
- seed: 200007
  score: 0.8686
  worst_mm: 1.3
- seed: 200008
  score: 0.8908
  worst_mm: 1.6
- seed: 200009
  score: 0.876
  worst_mm: 1.7
- seed: 200010
  score: 0.8629
  worst_mm: 1.7
- seed: 200011
  score: 0.8803
  worst_mm: 1.8
- seed: 200012
  score: 0.8294
  worst_mm: 0.1
- seed: 200013
  score: 0.888
  worst_mm: 0.1
- seed: 200014
  score: 0.8608
  worst_mm: 1.6
- seed: 200015
  score: 0.8806
  worst_mm: 1.8
- seed: 200016
  score: 0.8628
  worst_mm: 1.3
- seed: 200017
  score: 0.8799
  worst_mm: 0.1
- seed: 200018
  score: 0.89
  worst_mm: 1.6
- seed: 200019
  score: 0.8502
  worst_mm: 1.5
- seed: 200020
  score: 0.8906
  worst_mm: 1.7
- seed: 200021
  score: 0.878
  worst_mm: 0.1
- seed: 200022
  score: 0.8671
  worst_mm: 1.5
- seed: 200023
  score: 0.8854
  worst_mm: 1.2
- seed: 200024
  score: 0.6458
  worst_mm: 73.4
- seed: 200025
  score: 0.877
  worst_mm: 1.6
- seed: 200026
  score: 0.8714
  worst_mm: 1.7
- seed: 200027
  score: 0.8875
  worst_mm: 1.3
- seed: 200028
  score: 0.8751
  worst_mm: 0.8
- seed: 200029
  score: 0.8855
  worst_mm: 1.7
- seed: 200030
  score: 0.8689
  worst_mm: 1.8
- seed: 200031
  score: 0.8686
  worst_mm: 1.7
- seed: 200032
  score: 0.8915
  worst_mm: 1.3
- seed: 200033
  score: 0.8763
  worst_mm: 1.5
- seed: 200034
  score: 0.8868
  worst_mm: 0.7
- seed: 200035
  score: 0.8756
  worst_mm: 0.1
- seed: 200036
  score: 0.6985
  worst_mm: 63.1
- seed: 200037
  score: 0.8778
  worst_mm: 1.6
- seed: 200038
  score: 0.8828
  worst_mm: 1.7
- seed: 200039
  score: 0.8729
  worst_mm: 1.7
- seed: 200040
  score: 0.8796
  worst_mm: 1.5
- seed: 200041
  score: 0.867
  worst_mm: 1.3
- seed: 200042
  score: 0.8953
  worst_mm: 1.8
- seed: 200043
  score: 0.8723
  worst_mm: 1.7
- seed: 200044
  score: 0.8752
  worst_mm: 1.6
- seed: 200045
  score: 0.8448
  worst_mm: 0.1
- seed: 200046
  score: 0.8463
  worst_mm: 26.8
- seed: 200047
  score: 0.8908
  worst_mm: 0.1
- seed: 200048
  score: 0.8802
  worst_mm: 0.3
- seed: 200049
  score: 0.8839
  worst_mm: 1.0
- seed: 200050
  score: 0.8439
  worst_mm: 0.4
- seed: 200051
  score: 0.9061
  worst_mm: 1.6
- seed: 200052
  score: 0.8753
  worst_mm: 1.3
- seed: 200053
  score: 0.8696
  worst_mm: 1.3
- seed: 200054
  score: 0.893
  worst_mm: 0.1
- seed: 200055
  score: 0.8884
  worst_mm: 1.0
- seed: 200056
  score: 0.8958
  worst_mm: 1.6
- seed: 200057
  score: 0.8843
  worst_mm: 1.2
- seed: 200058
  score: 0.8876
  worst_mm: 0.1
- seed: 200059
  score: 0.8435
  worst_mm: 1.8
- seed: 200060
  score: 0.8402
  worst_mm: 1.6
- seed: 200061
  score: 0.8948
  worst_mm: 1.2
- seed: 200062
  score: 0.8752
  worst_mm: 1.7
- seed: 200063
  score: 0.5792
  worst_mm: 81.8
- seed: 200064
  score: 0.8581
  worst_mm: 0.3
- seed: 200065
  score: 0.8921
  worst_mm: 1.7
- seed: 200066
  score: 0.8818
  worst_mm: 0.1
- seed: 200067
  score: 0.8858
  worst_mm: 1.2
- seed: 200068
  score: 0.8767
  worst_mm: 1.7
- seed: 200069
  score: 0.8651
  worst_mm: 1.5
- seed: 200070
  score: 0.8863
  worst_mm: 1.7
- seed: 200071
  score: 0.892
  worst_mm: 0.1
- seed: 200072
  score: 0.8881
  worst_mm: 0.1
- seed: 200073
  score: 0.6456
  worst_mm: 69.8
- seed: 200074
  score: 0.8324
  worst_mm: 26.2
- seed: 200075
  score: 0.8887
  worst_mm: 0.7
- seed: 200076
  score: 0.8636
  worst_mm: 0.3
- seed: 200077
  score: 0.6503
  worst_mm: 60.3
- seed: 200078
  score: 0.8553
  worst_mm: 0.1
- seed: 200079
  score: 0.8807
  worst_mm: 1.3
- seed: 200080
  score: 0.9023
  worst_mm: 1.8
- seed: 200081
  score: 0.8792
  worst_mm: 1.7
- seed: 200082
  score: 0.8898
  worst_mm: 1.7
- seed: 200083
  score: 0.8835
  worst_mm: 1.8
- seed: 200084
  score: 0.8767
  worst_mm: 1.9
- seed: 200085
  score: 0.8959
  worst_mm: 1.3
- seed: 200086
  score: 0.8778
  worst_mm: 0.1
- seed: 200087
  score: 0.872
  worst_mm: 1.4
- seed: 200088
  score: 0.8854
  worst_mm: 1.7
- seed: 200089
  score: 0.8703
  worst_mm: 1.8
- seed: 200090
  score: 0.8865
  worst_mm: 1.7
- seed: 200091
  score: 0.867
  worst_mm: 1.4
- seed: 200092
  score: 0.8831
  worst_mm: 1.8
- seed: 200093
  score: 0.8796
  worst_mm: 1.2
- seed: 200094
  score: 0.8851
  worst_mm: 1.8
- seed: 200095
  score: 0.8954
  worst_mm: 1.5
- seed: 200096
  score: 0.6107
  worst_mm: 70.9
- seed: 200097
  score: 0.8638
  worst_mm: 0.1
- seed: 200098
  score: 0.8775
  worst_mm: 0.3
- seed: 200099
  score: 0.8843
  worst_mm: 1.6
- seed: 200100
  score: 0.8811
  worst_mm: 1.8
- seed: 200101
  score: 0.8777
  worst_mm: 1.7
- seed: 200102
  score: 0.8657
  worst_mm: 1.4
- seed: 200103
  score: 0.8872
  worst_mm: 0.1
- seed: 200104
  score: 0.8577
  worst_mm: 0.1
- seed: 200105
  score: 0.8779
  worst_mm: 1.8
- seed: 200106
  score: 0.8744
  worst_mm: 1.6
- seed: 200107
  score: 0.8708
  worst_mm: 1.7
- seed: 200108
  score: 0.8567
  worst_mm: 1.6
- seed: 200109
  score: 0.8622
  worst_mm: 1.6
- seed: 200110
  score: 0.8746
  worst_mm: 0.1
- seed: 200111
  score: 0.8632
  worst_mm: 0.1
- seed: 200112
  score: 0.9014
  worst_mm: 1.7
- seed: 200113
  score: 0.8605
  worst_mm: 1.7
- seed: 200114
  score: 0.8681
  worst_mm: 1.6
- seed: 200115
  score: 0.8932
  worst_mm: 1.6
- seed: 200116
  score: 0.8782
  worst_mm: 1.8
- seed: 200117
  score: 0.873
  worst_mm: 21.0
- seed: 200118
  score: 0.8614
  worst_mm: 1.7
- seed: 200119
  score: 0.8889
  worst_mm: 1.8
- seed: 200120
  score: 0.8562
  worst_mm: 1.2
- seed: 200121
  score: 0.8729
  worst_mm: 18.9
- seed: 200122
  score: 0.8925
  worst_mm: 1.6
- seed: 200123
  score: 0.8594
  worst_mm: 1.7
- seed: 200124
  score: 0.8623
  worst_mm: 1.8
- seed: 200125
  score: 0.8183
  worst_mm: 25.9
- seed: 200126
  score: 0.8422
  worst_mm: 25.3
- seed: 200127
  score: 0.8895
  worst_mm: 0.1
- seed: 200128
  score: 0.8757
  worst_mm: 0.1
- seed: 200129
  score: 0.8743
  worst_mm: 0.1
- seed: 200130
  score: 0.8592
  worst_mm: 0.6
- seed: 200131
  score: 0.8696
  worst_mm: 1.2
- seed: 200132
  score: 0.8561
  worst_mm: 1.5
- seed: 200133
  score: 0.8775
  worst_mm: 1.3
- seed: 200134
  score: 0.485
  worst_mm: 87.1
- seed: 200135
  score: 0.8953
  worst_mm: 1.7
- seed: 200136
  score: 0.8543
  worst_mm: 1.4
- seed: 200137
  score: 0.8721
  worst_mm: 10.4
- seed: 200138
  score: 0.8931
  worst_mm: 1.2
- seed: 200139
  score: 0.8474
  worst_mm: 0.2
- seed: 200140
  score: 0.8478
  worst_mm: 27.1
- seed: 200141
  score: 0.8502
  worst_mm: 1.5
- seed: 200142
  score: 0.8605
  worst_mm: 1.3
- seed: 200143
  score: 0.8374
  worst_mm: 1.6
- seed: 200144
  score: 0.9008
  worst_mm: 1.5
- seed: 200145
  score: 0.8643
  worst_mm: 1.4
- seed: 200146
  score: 0.8132
  worst_mm: 26.3
- seed: 200147
  score: 0.5707
  worst_mm: 51.4
- seed: 200148
  score: 0.6834
  worst_mm: 69.5
- seed: 200149
  score: 0.8537
  worst_mm: 0.5
- seed: 200150
  score: 0.8623
  worst_mm: 0.2
- seed: 200151
  score: 0.8549
  worst_mm: 25.4
- seed: 200152
  score: 0.8514
  worst_mm: 1.6
- seed: 200153
  score: 0.8959
  worst_mm: 1.0
- seed: 200154
  score: 0.8869
  worst_mm: 0.1
- seed: 200155
  score: 0.8762
  worst_mm: 1.4
- seed: 200156
  score: 0.8756
  worst_mm: 1.7
- seed: 200157
  score: 0.5777
  worst_mm: 81.6
- seed: 200158
  score: 0.8851
  worst_mm: 1.6
- seed: 200159
  score: 0.8898
  worst_mm: 0.1
- seed: 200160
  score: 0.8812
  worst_mm: 1.6
- seed: 200161
  score: 0.8844
  worst_mm: 1.7
- seed: 200162
  score: 0.8762
  worst_mm: 1.7
- seed: 200163
  score: 0.8634
  worst_mm: 1.2
- seed: 200164
  score: 0.8928
  worst_mm: 0.1
- seed: 200165
  score: 0.868
  worst_mm: 1.7
- seed: 200166
  score: 0.8799
  worst_mm: 1.2
- seed: 200167
  score: 0.8869
  worst_mm: 0.7
- seed: 200168
  score: 0.8331
  worst_mm: 1.6
- seed: 200169
  score: 0.5916
  worst_mm: 64.2
- seed: 200170
  score: 0.8728
  worst_mm: 1.8
- seed: 200171
  score: 0.8782
  worst_mm: 0.1
- seed: 200172
  score: 0.8587
  worst_mm: 0.9
- seed: 200173
  score: 0.8738
  worst_mm: 1.5
- seed: 200174
  score: 0.8708
  worst_mm: 0.7
- seed: 200175
  score: 0.8416
  worst_mm: 0.5
- seed: 200176
  score: 0.6804
  worst_mm: 57.1
- seed: 200177
  score: 0.8872
  worst_mm: 1.4
- seed: 200178
  score: 0.6457
  worst_mm: 68.8
- seed: 200179
  score: 0.6573
  worst_mm: 86.7
- seed: 200180
  score: 0.8952
  worst_mm: 1.3
- seed: 200181
  score: 0.8814
  worst_mm: 0.1
- seed: 200182
  score: 0.873
  worst_mm: 0.4
- seed: 200183
  score: 0.6856
  worst_mm: 81.9
- seed: 200184
  score: 0.8838
  worst_mm: 0.1
- seed: 200185
  score: 0.8882
  worst_mm: 0.1
- seed: 200186
  score: 0.8452
  worst_mm: 1.7
- seed: 200187
  score: 0.8474
  worst_mm: 1.2
- seed: 200188
  score: 0.8741
  worst_mm: 1.8
- seed: 200189
  score: 0.8977
  worst_mm: 0.9
- seed: 200190
  score: 0.8733
  worst_mm: 1.5
- seed: 200191
  score: 0.8607
  worst_mm: 1.5
- seed: 200192
  score: 0.855
  worst_mm: 1.6
- seed: 200193
  score: 0.9047
  worst_mm: 1.1
- seed: 200194
  score: 0.9052
  worst_mm: 1.6
- seed: 200195
  score: 0.8733
  worst_mm: 1.3
- seed: 200196
  score: 0.8543
  worst_mm: 1.7
- seed: 200197
  score: 0.8809
  worst_mm: 0.9
- seed: 200198
  score: 0.8772
  worst_mm: 1.8
- seed: 200199
  score: 0.8771
  worst_mm: 1.5
- seed: 200200
  score: 0.9029
  worst_mm: 1.2
- seed: 200201
  score: 0.8767
  worst_mm: 1.6
- seed: 200202
  score: 0.8736
  worst_mm: 0.2
- seed: 200203
  score: 0.8738
  worst_mm: 0.6
- seed: 200204
  score: 0.8362
  worst_mm: 1.6
- seed: 200205
  score: 0.8371
  worst_mm: 1.7
- seed: 200206
  score: 0.8623
  worst_mm: 1.6
- seed: 200207
  score: 0.8589
  worst_mm: 1.6
- seed: 200208
  score: 0.8421
  worst_mm: 1.4
- seed: 200209
  score: 0.8671
  worst_mm: 1.5
- seed: 200210
  score: 0.8852
  worst_mm: 1.3
- seed: 200211
  score: 0.8924
  worst_mm: 1.7
- seed: 200212
  score: 0.8933
  worst_mm: 1.6
- seed: 200213
  score: 0.885
  worst_mm: 0.7
- seed: 200214
  score: 0.8715
  worst_mm: 0.2
- seed: 200215
  score: 0.9165
  worst_mm: 0.1
- seed: 200216
  score: 0.8917
  worst_mm: 1.7
- seed: 200217
  score: 0.8768
  worst_mm: 0.1
- seed: 200218
  score: 0.8675
  worst_mm: 1.6
- seed: 200219
  score: 0.8646
  worst_mm: 1.4
- seed: 200220
  score: 0.8656
  worst_mm: 0.1
- seed: 200221
  score: 0.8576
  worst_mm: 1.8
- seed: 200222
  score: 0.8709
  worst_mm: 1.5
- seed: 200223
  score: 0.8663
  worst_mm: 1.3
- seed: 200224
  score: 0.8562
  worst_mm: 16.8
- seed: 200225
  score: 0.6302
  worst_mm: 79.1
- seed: 200226
  score: 0.8804
  worst_mm: 0.2
- seed: 200227
  score: 0.8795
  worst_mm: 1.7
- seed: 200228
  score: 0.8843
  worst_mm: 0.1
- seed: 200229
  score: 0.8501
  worst_mm: 1.4
- seed: 200230
  score: 0.862
  worst_mm: 1.5
- seed: 200231
  score: 0.869
  worst_mm: 1.6
- seed: 200232
  score: 0.8714
  worst_mm: 1.7
- seed: 200233
  score: 0.8478
  worst_mm: 1.6
- seed: 200234
  score: 0.8828
  worst_mm: 1.6
- seed: 200235
  score: 0.8569
  worst_mm: 1.0
- seed: 200236
  score: 0.8412
  worst_mm: 1.4
- seed: 200237
  score: 0.876
  worst_mm: 1.4
- seed: 200238
  score: 0.8467
  worst_mm: 1.6
- seed: 200239
  score: 0.8858
  worst_mm: 0.1
- seed: 200240
  score: 0.8937
  worst_mm: 0.9
- seed: 200241
  score: 0.8792
  worst_mm: 0.8
- seed: 200242
  score: 0.9031
  worst_mm: 0.1
- seed: 200243
  score: 0.7088
  worst_mm: 78.3
- seed: 200244
  score: 0.8914
  worst_mm: 0.1
- seed: 200245
  score: 0.8739
  worst_mm: 0.8
- seed: 200246
  score: 0.8835
  worst_mm: 1.7
- seed: 200247
  score: 0.8889
  worst_mm: 0.1
- seed: 200248
  score: 0.8662
  worst_mm: 1.0
- seed: 200249
  score: 0.8791
  worst_mm: 1.5
- seed: 200250
  score: 0.853
  worst_mm: 0.1
- seed: 200251
  score: 0.8959
  worst_mm: 0.1
- seed: 200252
  score: 0.8661
  worst_mm: 1.6
- seed: 200253
  score: 0.8677
  worst_mm: 1.5
- seed: 200254
  score: 0.9046
  worst_mm: 1.7
- seed: 200255
  score: 0.8608
  worst_mm: 0.2
- seed: 200256
  score: 0.8586
  worst_mm: 0.6
- seed: 200257
  score: 0.8781
  worst_mm: 1.5
- seed: 200258
  score: 0.8699
  worst_mm: 1.6
- seed: 200259
  score: 0.8655
  worst_mm: 1.6
- seed: 200260
  score: 0.8694
  worst_mm: 1.6
- seed: 200261
  score: 0.864
  worst_mm: 1.1
- seed: 200262
  score: 0.8972
  worst_mm: 0.1
- seed: 200263
  score: 0.8743
  worst_mm: 0.1
- seed: 200264
  score: 0.8646
  worst_mm: 0.2
- seed: 200265
  score: 0.869
  worst_mm: 1.6
- seed: 200266
  score: 0.5924
  worst_mm: 74.5
- seed: 200267
  score: 0.8768
  worst_mm: 0.1
- seed: 200268
  score: 0.8846
  worst_mm: 1.5
- seed: 200269
  score: 0.8644
  worst_mm: 1.5
- seed: 200270
  score: 0.637
  worst_mm: 70.4
- seed: 200271
  score: 0.8802
  worst_mm: 0.3
- seed: 200272
  score: 0.8744
  worst_mm: 1.5
- seed: 200273
  score: 0.8334
  worst_mm: 1.7
- seed: 200274
  score: 0.8836
  worst_mm: 1.2
- seed: 200275
  score: 0.8634
  worst_mm: 0.6
- seed: 200276
  score: 0.8782
  worst_mm: 1.4
- seed: 200277
  score: 0.8746
  worst_mm: 1.8
- seed: 200278
  score: 0.8652
  worst_mm: 1.8
- seed: 200279
  score: 0.8881
  worst_mm: 1.5
- seed: 200280
  score: 0.8523
  worst_mm: 1.7
- seed: 200281
  score: 0.8747
  worst_mm: 1.4
- seed: 200282
  score: 0.8626
  worst_mm: 1.4
- seed: 200283
  score: 0.8435
  worst_mm: 1.7
- seed: 200284
  score: 0.8711
  worst_mm: 1.1
- seed: 200285
  score: 0.6843
  worst_mm: 90.1
- seed: 200286
  score: 0.8906
  worst_mm: 0.7
- seed: 200287
  score: 0.8915
  worst_mm: 0.4
- seed: 200288
  score: 0.8581
  worst_mm: 1.6
- seed: 200289
  score: 0.8805
  worst_mm: 0.1
- seed: 200290
  score: 0.8407
  worst_mm: 1.5
- seed: 200291
  score: 0.8873
  worst_mm: 1.6
- seed: 200292
  score: 0.8646
  worst_mm: 1.7
- seed: 200293
  score: 0.8705
  worst_mm: 1.6
- seed: 200294
  score: 0.8746
  worst_mm: 0.2
- seed: 200295
  score: 0.8781
  worst_mm: 1.8
- seed: 200296
  score: 0.8774
  worst_mm: 1.7
- seed: 200297
  score: 0.8513
  worst_mm: 0.0
- seed: 200298
  score: 0.881
  worst_mm: 0.1
- seed: 200299
  score: 0.8758
  worst_mm: 1.1
