<?xml version="1.0"?>
<!-- MB-LBP cascade written by richmap train-detector; loads in OpenCV's cv::CascadeClassifier. -->
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>LBP</featureType>
  <height>36</height>
  <width>24</width>
  <stageParams>
    <boostType>GAB</boostType>
    <minHitRate>9.950000000e-01</minHitRate>
    <maxFalseAlarm>5.000000000e-01</maxFalseAlarm>
    <weightTrimRate>9.500000000e-01</weightTrimRate>
    <maxDepth>1</maxDepth>
    <maxWeakCount>100</maxWeakCount></stageParams>
  <featureParams>
    <maxCatCount>256</maxCatCount>
    <featSize>1</featSize></featureParams>
  <stageNum>20</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.085768938e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 37163043 3080423 16973831 2293771 58916867 1362036771 34275875 1932200747</internalNodes>
          <leafValues>
            5.097029805e-01 -7.813141942e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 43229315 12763819 33652744 15114955 1082360327 8421415 -2134695870 821034671</internalNodes>
          <leafValues>
            4.219816029e-01 -6.076789498e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 319422474 -1073020797 51052547 106627079 33783809 1905492098 34285867 -1545721560</internalNodes>
          <leafValues>
            3.820505738e-01 -5.593698621e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 -539021849 1382744843 -1851711486 679727395 -1845296863 16909587 -1257688767 1399288679</internalNodes>
          <leafValues>
            3.543315232e-01 -5.873941779e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 538988800 -1034529533 -459095731 -2090823653 537023812 21025859 -406626139 396926940</internalNodes>
          <leafValues>
            5.082625151e-01 -4.308169782e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>7</maxWeakCount>
      <stageThreshold>-1.240892172e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 0 537002179 0 -435093469 285409543 17764363 -1877243901 -136332353</internalNodes>
          <leafValues>
            3.287482858e-01 -7.707253695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 -998397425 283054095 269680642 543097615 19079507 1359417378 -1056361629 1936159639</internalNodes>
          <leafValues>
            3.375066221e-01 -5.658395290e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 97793797 -2141285491 16994445 -1073638524 977492855 -319065233 -1156605097 -3261459</internalNodes>
          <leafValues>
            3.098522723e-01 -5.540797710e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 -2104524665 -2048983033 -2147024890 -1937551145 34145031 -1468694528 9273396 610010319</internalNodes>
          <leafValues>
            3.529686332e-01 -4.778418541e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 537557507 109265113 -787001285 -1874247365 -945602814 -1866203775 -1601011129 -1476482051</internalNodes>
          <leafValues>
            3.367014229e-01 -5.281639099e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 807075857 1387987107 16973954 924516355 1001095347 539688963 9111595 319556121</internalNodes>
          <leafValues>
            2.695371211e-01 -5.863319039e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 70539780 1680736354 -738077371 -1437005315 1888680528 1410059482 278401365 773855656</internalNodes>
          <leafValues>
            5.222890377e-01 -3.709638715e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>8</maxWeakCount>
      <stageThreshold>-9.357797503e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 12 18557447 -2147418101 1073979402 1769483 868432295 554148047 53149955 612311182</internalNodes>
          <leafValues>
            2.669836879e-01 -6.852723360e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 1048593 -838844141 65537 1312949507 -2130065147 -436106749 134330373 -15954003</internalNodes>
          <leafValues>
            3.409221470e-01 -5.139198899e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1096618256 1343815939 1627455620 39780390 822294288 295837828 361177607 1677142831</internalNodes>
          <leafValues>
            3.538390696e-01 -4.173051417e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 -2076178875 -2135109183 1091191119 -362099897 -1055415452 -1040205233 -2130541818 -82904083</internalNodes>
          <leafValues>
            2.424685210e-01 -5.685670972e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 42340354 616169859 1461125152 823328783 975897250 554041363 9111586 50334092</internalNodes>
          <leafValues>
            4.862924218e-01 -3.195971549e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 547775493 1221251471 1611317531 -523321121 335706438 1410463443 -1755664073 -1619484724</internalNodes>
          <leafValues>
            2.882073224e-01 -5.321148038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 -46399511 -771915551 202588483 785711279 461875611 1914896563 1882968655 67076847</internalNodes>
          <leafValues>
            2.888818979e-01 -5.736557245e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 50331659 1107427515 196611 1699938311 -1996292043 823067272 42674730 -1822809667</internalNodes>
          <leafValues>
            2.622572184e-01 -5.826916099e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>10</maxWeakCount>
      <stageThreshold>-1.126271725e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 20 38141988 -851160888 67437066 -300677874 -2012705216 1259129356 729911044 -47935864</internalNodes>
          <leafValues>
            3.186337948e-01 -4.616484046e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 14234147 46563411 213636 673384541 1627595427 10723843 42926615 1649347327</internalNodes>
          <leafValues>
            3.888830543e-01 -4.159154892e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 585581057 -1832468331 25362594 -962878690 -784135421 -205354489 277545349 1435238700</internalNodes>
          <leafValues>
            3.894019425e-01 -3.589389622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 134223913 171114771 348503 642976195 37259299 736834171 832280627 1052451765</internalNodes>
          <leafValues>
            3.307982981e-01 -4.276638627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 262400 433647885 67590 114234119 270534656 1636343968 824983554 998907655</internalNodes>
          <leafValues>
            3.397279382e-01 -3.966835737e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 268783943 -1853713146 16878959 -527760979 -1705635739 -815341625 -1682210745 -1073987651</internalNodes>
          <leafValues>
            2.819501758e-01 -5.258120298e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 805585743 1685439063 -654294760 234946862 406962690 10552203 -402411904 395675504</internalNodes>
          <leafValues>
            3.707104027e-01 -3.828901947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 7488897 1012821588 1100427295 -1562902510 -960236729 1411883012 573251588 87695593</internalNodes>
          <leafValues>
            3.743090928e-01 -3.687370121e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 1985798287 -514448665 302514250 -1060174427 177009391 1879142427 663257103 123565487</internalNodes>
          <leafValues>
            3.676839471e-01 -3.989120424e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 4202497 -1068773374 2 -2142433208 8628706 -800337919 1089175748 -1749340212</internalNodes>
          <leafValues>
            3.050957620e-01 -4.548153281e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>11</maxWeakCount>
      <stageThreshold>-1.113801837e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 30 34210049 269090831 16777477 720911 50528257 285409418 34211843 -1482029000</internalNodes>
          <leafValues>
            2.418108135e-01 -5.304659605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 145 1426063627 194 1460229517 176286549 -1023308533 -2146951113 -15945841</internalNodes>
          <leafValues>
            2.840191722e-01 -5.862683654e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 130967975 1258590613 1364771215 219239238 1210284987 367133635 -1066407157 498843647</internalNodes>
          <leafValues>
            2.634155452e-01 -4.655542672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -757603921 -1072459774 1075044360 -933796213 -1610118538 1084326050 1152116803 1461791695</internalNodes>
          <leafValues>
            2.668402195e-01 -4.844080210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 74501 -2008091733 1078149442 -1069891117 -509939084 -88802827 -1207712943 -1075925540</internalNodes>
          <leafValues>
            2.762665451e-01 -4.414749444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 1765487106 -1325312921 1225357570 1102425055 54727531 285746201 1880228627 863992415</internalNodes>
          <leafValues>
            2.439567596e-01 -4.716702402e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 541365589 1623527529 167169 -1240117921 868345829 -1844772845 436788903 513555952</internalNodes>
          <leafValues>
            3.447749615e-01 -3.842352629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 43663904 -1329922013 337051810 1137315846 707461249 -467435357 764715 319330765</internalNodes>
          <leafValues>
            3.744196892e-01 -3.578799367e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 84422438 -150489071 16842754 1074020358 641767218 1195481130 26988549 933178346</internalNodes>
          <leafValues>
            3.393211365e-01 -4.149912894e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 -901221517 -388116457 1094959492 -166559226 -1060740994 -675116406 -1857429324 897459005</internalNodes>
          <leafValues>
            3.504822552e-01 -3.985008299e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 74736453 -873758589 -1575175925 -1998482571 -1476269541 -1607229389 -995037098 1514692909</internalNodes>
          <leafValues>
            3.604677022e-01 -3.822400272e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>12</maxWeakCount>
      <stageThreshold>-1.294563413e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 41 336986452 -287423232 67436831 -838073335 -1988039992 -280116864 -1987540344 -1273908</internalNodes>
          <leafValues>
            1.586854458e-01 -6.258503199e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 -1589173469 297936967 285278211 8847491 -1977144601 268673219 -1305595131 1079913180</internalNodes>
          <leafValues>
            3.803800344e-01 -3.432994485e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 12927616 1264425163 20971526 -1286667962 -1508660987 16646272 25239555 323476399</internalNodes>
          <leafValues>
            2.788153589e-01 -4.262951314e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 44 428867984 -1889926919 554035104 -1411676295 1201289575 -1415956270 -2078588047 1069427548</internalNodes>
          <leafValues>
            2.815065682e-01 -4.122102261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 13567394 987127877 -2146990780 -1563033435 -1951948005 9414720 1648089696 124258520</internalNodes>
          <leafValues>
            4.381082952e-01 -2.610630691e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 1114630095 281116694 -1585372981 67725453 -1875117313 -494206429 1224673799 937368303</internalNodes>
          <leafValues>
            2.432705313e-01 -4.973417521e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 1103445885 1963421968 1359283185 294854742 168895 -611674068 742497243 404560271</internalNodes>
          <leafValues>
            2.872793972e-01 -4.149022102e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 -1536929163 -1060976382 -208608331 -428106330 -92206475 -582563901 -2138330564 -1076348072</internalNodes>
          <leafValues>
            2.924360633e-01 -4.145986736e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 143656324 1124364932 -2059328630 1208025376 457257727 729875110 138809923 1469000367</internalNodes>
          <leafValues>
            2.600066364e-01 -4.461066425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 50 -2080369461 -180647543 512 1174831454 -1459248377 285328128 570893141 924117546</internalNodes>
          <leafValues>
            3.485092223e-01 -3.591180444e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 51 -524400127 -1786531813 -1584463094 -1582067173 599918727 -524222201 279904363 -1525940216</internalNodes>
          <leafValues>
            2.747899592e-01 -4.599716365e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 52 67116613 749345907 -1874766581 648220025 -1234052494 1453574844 823932181 616832386</internalNodes>
          <leafValues>
            4.496835768e-01 -3.008185327e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>13</maxWeakCount>
      <stageThreshold>-8.153263927e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 53 1688338437 1086723328 547557636 -1593958147 -1572631743 1346500800 -1519766671 -949470139</internalNodes>
          <leafValues>
            2.920354009e-01 -3.881071210e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 54 5185552 14092685 16842784 1120862505 -2146452305 -1060304755 -1052147249 -1879111201</internalNodes>
          <leafValues>
            2.908515334e-01 -4.977786839e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 55 273088513 657817689 16781615 -1055805035 1384921650 1914340043 2051685121 1968667615</internalNodes>
          <leafValues>
            2.871985435e-01 -3.845446110e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 56 295375357 1030984403 17434061 203097347 1073790142 -754581335 1495152942 203101719</internalNodes>
          <leafValues>
            2.414715290e-01 -4.046946466e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 57 1048609 -1022291959 1048610 1916829699 17302048 1096491019 4752305 869413065</internalNodes>
          <leafValues>
            3.062590659e-01 -3.645240664e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 58 -1598865373 -1515290486 -1585247954 923992321 -1342043632 -1551136757 713689263 -1375206900</internalNodes>
          <leafValues>
            2.574684918e-01 -5.173766613e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 59 715944000 -1803357039 -2062973929 -1830842403 -501066250 538206546 -187784393 -1329521165</internalNodes>
          <leafValues>
            3.016579449e-01 -3.546431363e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 60 1183049219 -114952948 -1022242273 -1030536969 575359045 591646151 -90447311 -4264516</internalNodes>
          <leafValues>
            2.092965245e-01 -5.238663554e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 61 -653416383 2143801411 553732368 667222082 1090685447 50809296 -2113426760 121047663</internalNodes>
          <leafValues>
            2.118899226e-01 -4.491245747e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 62 1095368813 -23506943 6291848 -700971771 597863129 -2097119079 134396576 -201380929</internalNodes>
          <leafValues>
            2.345004678e-01 -5.069162846e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 63 2115423 1314739465 -2130614965 -1459305553 1260386363 -1164017232 -1061032739 1244819964</internalNodes>
          <leafValues>
            2.767879963e-01 -4.100809097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 64 1075443776 1943782615 1364248904 633848015 1402921291 1103704076 134880335 1131761063</internalNodes>
          <leafValues>
            3.501487970e-01 -3.259038031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 65 21367226 -406567691 -716437689 -542310129 -2139047215 620792329 -2079749128 -540267620</internalNodes>
          <leafValues>
            2.055268586e-01 -5.155298114e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-8.287302852e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 66 286785560 1153942087 559218752 989205533 -1073650939 1631593024 -1287609856 1996517636</internalNodes>
          <leafValues>
            3.754940629e-01 -2.835289836e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 67 33558529 13306506 34013186 1074724867 50462755 589496467 37945345 -793870168</internalNodes>
          <leafValues>
            3.086819947e-01 -3.271461129e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 68 855845228 671896577 1090585922 -752385773 -1290706828 -1548830360 -531721628 -1077003060</internalNodes>
          <leafValues>
            2.750176191e-01 -3.760643005e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 69 -1607847858 546045959 32778 235667591 707463842 1661010450 107140 1742537215</internalNodes>
          <leafValues>
            3.878547251e-01 -2.621231973e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 70 67658321 537411907 1364742411 -1374535358 -1740633908 1076644417 -1685903101 87820601</internalNodes>
          <leafValues>
            3.446643651e-01 -3.262760639e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 71 1666044225 1364554173 -237942777 85921843 1388380547 1561534491 -1380767465 931072831</internalNodes>
          <leafValues>
            2.001367956e-01 -5.176789165e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 72 620785230 926036227 1111494914 1928566243 1963170855 360741643 35721761 -1610727938</internalNodes>
          <leafValues>
            2.921587527e-01 -3.598093688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 73 1703971 196618 589835 852515 18588427 33751051 721030 -209812823</internalNodes>
          <leafValues>
            1.761852503e-01 -5.335664749e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 74 -1696059914 751567943 25690251 -1418209191 984387558 1132691849 -284329665 -1350687330</internalNodes>
          <leafValues>
            2.457863688e-01 -4.321150780e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 75 1949240807 -1450126900 -2147444297 -569941613 -2012062855 -145464523 -1408593745 -1171459</internalNodes>
          <leafValues>
            2.024159282e-01 -5.264233351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 76 -1579731839 42929383 269570178 1674660747 -32868809 -1545922543 1335535599 656030283</internalNodes>
          <leafValues>
            2.249076962e-01 -4.390620887e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 77 277873268 -2681597 268502016 -1039072573 -1995930920 312715400 17342835 681053007</internalNodes>
          <leafValues>
            3.475461006e-01 -3.100379109e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 78 -1069541578 -396619745 67177490 190054537 1363343502 13107213 1229637760 2013239448</internalNodes>
          <leafValues>
            3.129135072e-01 -3.730772436e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 79 1090605455 1459863625 548428554 387661919 143189551 -561538553 -1719039701 1276099455</internalNodes>
          <leafValues>
            2.456630468e-01 -4.524628818e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>15</maxWeakCount>
      <stageThreshold>-1.111068368e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 80 -1330770931 -891322039 -184217255 1518768278 -1471979513 -1042249558 -745991615 1459752940</internalNodes>
          <leafValues>
            2.611699700e-01 -3.710809648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 81 605434901 2034618643 288416279 1071878582 -1983198839 -1089773426 1753531 1534819367</internalNodes>
          <leafValues>
            3.347406983e-01 -3.296687305e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 82 364712447 2069565913 1372784257 232626653 25886927 1992884778 172513283 220801175</internalNodes>
          <leafValues>
            2.721939981e-01 -3.365396857e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 83 -1561706491 -2054057841 1610973444 -1828552575 -515866094 -2080005237 -536108938 -1021837299</internalNodes>
          <leafValues>
            2.354803234e-01 -3.898549974e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 84 -1758129920 -319843053 -1845284798 -1361018762 604434692 5195266 243801104 973880868</internalNodes>
          <leafValues>
            4.260971248e-01 -2.511028945e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 85 235678032 1637818377 1435108108 33737863 -926274983 -200570878 311569024 133828408</internalNodes>
          <leafValues>
            4.463005960e-01 -1.912730038e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 86 240593825 185019139 -1675228926 109904810 268772175 1259681035 672091185 640637691</internalNodes>
          <leafValues>
            3.214557171e-01 -3.148654699e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 87 230824471 323354787 -1471586917 1426882883 13142462 -542465917 310913451 1208360047</internalNodes>
          <leafValues>
            3.234781325e-01 -3.170112967e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 88 -1601929619 8605968 -1073491765 -1905131452 -1610464140 1435879395 539720118 -258855563</internalNodes>
          <leafValues>
            2.803084552e-01 -3.575864732e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 89 -1606287323 1659998217 -805240125 1880047690 675483877 1079085714 -421961167 -754001028</internalNodes>
          <leafValues>
            3.235954940e-01 -3.138976991e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 90 8454144 405406218 545263874 1922699411 564265088 1084424715 -1716472931 19472751</internalNodes>
          <leafValues>
            3.212719560e-01 -3.162057996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 91 690481473 344736137 -1062584291 813187090 -476953142 896226569 -266099662 -1619098231</internalNodes>
          <leafValues>
            2.341535836e-01 -4.662154913e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 92 475991396 1208361042 1358954760 293024414 -1320518209 -460290037 -527826816 -585487425</internalNodes>
          <leafValues>
            2.730786204e-01 -3.998262584e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 93 16777217 1209008411 65539 1796669441 151191601 287777419 -2138398549 -136707596</internalNodes>
          <leafValues>
            2.536651492e-01 -4.463665187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 94 134230056 258769 1090537490 1079525634 -485557891 -108594711 -2138594555 1311905060</internalNodes>
          <leafValues>
            4.532039762e-01 -2.504788637e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>14</maxWeakCount>
      <stageThreshold>-1.197307110e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 95 124389904 -162778923 1319238540 1846604308 -1708589496 -674354680 -1758998760 -1090213236</internalNodes>
          <leafValues>
            1.851851791e-01 -4.256594777e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 96 391260801 -722136793 50331667 175997465 618420320 423166632 1082916867 855657987</internalNodes>
          <leafValues>
            3.867444694e-01 -2.172082514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 97 28838001 -241467377 83951663 -811663128 269596863 -956071486 1073809601 1335689444</internalNodes>
          <leafValues>
            2.155698389e-01 -4.094754159e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 98 1083261129 274137348 1358954762 143261894 16949387 155857283 54723362 327852160</internalNodes>
          <leafValues>
            2.241647542e-01 -3.704642355e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 99 1782061585 1891598481 229538 909312018 599851013 5341469 8552841 -2061892840</internalNodes>
          <leafValues>
            2.768842578e-01 -3.320034146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 100 16001557 2011119761 34878175 873667591 134822556 -1901625332 545315502 1293232427</internalNodes>
          <leafValues>
            3.193325698e-01 -2.747655511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 101 1572875591 1615790161 302190880 185139979 -1610530038 -2004827464 595826965 -1277787266</internalNodes>
          <leafValues>
            2.306035310e-01 -3.837763667e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 102 1141011399 202101296 1094865163 1117913259 -1073544996 -600888483 -1693218794 -1113714692</internalNodes>
          <leafValues>
            1.890505105e-01 -4.386624992e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 103 -309733564 2031375177 1132692136 1326389335 570606519 1093861435 -636886773 83978815</internalNodes>
          <leafValues>
            2.933499515e-01 -3.383896649e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 104 1151688256 1691799558 -1827682941 -1501100683 1353898672 -569652062 665923859 479683778</internalNodes>
          <leafValues>
            3.504855037e-01 -2.847547829e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 105 336023623 -380652086 -2096905509 -499952893 -1710476762 -138262075 -2104405856 -202654721</internalNodes>
          <leafValues>
            1.586353034e-01 -6.137205958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 106 403781125 542167363 306303240 1950761154 -1324486359 1916258375 -1643972301 669947390</internalNodes>
          <leafValues>
            2.578817010e-01 -3.771307766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 107 1016208542 -1908145979 -1876946814 71763620 1084887653 1531396114 -1073610752 1459360716</internalNodes>
          <leafValues>
            4.775373042e-01 -2.204259783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 108 -1262333483 -2064362369 1946751751 -1552184250 -1601056167 -790083950 -1474104473 -1588865831</internalNodes>
          <leafValues>
            2.214314491e-01 -4.647317231e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-9.555970430e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 109 16876 578176213 201376512 -53324594 -2147024829 1741832289 268648465 924323304</internalNodes>
          <leafValues>
            3.534540534e-01 -2.706306279e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 110 1661284899 344068295 1090584594 -1940979633 170375843 -1960144197 1264394965 -770022948</internalNodes>
          <leafValues>
            2.278597057e-01 -4.203532636e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 111 905147882 -1730578560 -456261308 -406451135 -1971237505 1343342918 -1164038782 -2081423124</internalNodes>
          <leafValues>
            3.812089860e-01 -1.960565150e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 112 849490276 -934147765 1342235210 923686 -1433772032 1344536707 -1062559182 389028281</internalNodes>
          <leafValues>
            2.881668508e-01 -3.383066952e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 113 1222318113 -541572617 461439043 1791820096 -1314475334 -1063222654 404357366 59351486</internalNodes>
          <leafValues>
            2.957185209e-01 -3.173687458e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 114 268711205 1373090651 -721244152 752551187 705364924 1124511796 1532053826 915741503</internalNodes>
          <leafValues>
            2.918109298e-01 -3.100035191e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 115 -2067512972 -589688803 4378 260833670 -1149003157 774053898 -1305861446 386412685</internalNodes>
          <leafValues>
            2.946493030e-01 -3.113533556e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 116 -2122558179 1415513299 -1810527997 -955035632 -1423964058 1719369771 -1064530761 -938868607</internalNodes>
          <leafValues>
            2.240853459e-01 -4.189808071e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 117 -132647675 -321926305 956499080 -288363095 -251596013 2004531213 1594057493 -835651531</internalNodes>
          <leafValues>
            2.677238584e-01 -3.522709012e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 118 64954679 -1051846649 16785408 1112629794 -889468257 1082916866 -2137390058 1372524174</internalNodes>
          <leafValues>
            2.157853246e-01 -4.480277002e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 119 -385809109 277287859 553898341 1151176755 16958139 -628588413 84519151 721637339</internalNodes>
          <leafValues>
            2.172122449e-01 -4.127253294e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 120 -2077368638 -418425609 -603861755 1558781175 584250067 1326436266 -1257102117 -1081338780</internalNodes>
          <leafValues>
            2.444328815e-01 -3.943784833e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 121 1927889155 571228419 -2147483648 -368958969 134224418 168338219 1359140691 -1760896736</internalNodes>
          <leafValues>
            2.965237796e-01 -3.208841085e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 122 -2103568540 1233371617 -2130392733 1275572610 -1610457475 -1448548884 -964014043 884494867</internalNodes>
          <leafValues>
            3.631646037e-01 -2.947148383e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 123 -1354252973 -145028795 -2096087025 -1287978955 -1170061202 -1790786633 -494286816 -1819132259</internalNodes>
          <leafValues>
            2.544837892e-01 -4.618804157e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 124 -1903153305 1512555729 214286538 1080427536 1882585982 1284161957 -1195114922 -1501005590</internalNodes>
          <leafValues>
            2.916467190e-01 -3.448229730e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 125 551638281 -1878634080 -469481187 -207896361 -800897971 1543646501 -1405003819 -1568265060</internalNodes>
          <leafValues>
            2.634257972e-01 -3.772675693e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 11 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-8.524249792e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 126 263447 1174426370 65799 -871627377 134595140 -569603582 -2013033660 -41023336</internalNodes>
          <leafValues>
            1.344909817e-01 -4.724770784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 127 808287786 811540559 -1342111744 47682311 -2105147263 335806496 50921600 924726847</internalNodes>
          <leafValues>
            3.496628702e-01 -2.166402638e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 128 16781572 -2103443326 -1996156662 655165999 -268297805 1770588248 420172647 1778126620</internalNodes>
          <leafValues>
            3.182371855e-01 -2.514756918e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 129 1088295384 -1266269220 214152 -568681524 42078067 -1879572403 1115922551 -141633060</internalNodes>
          <leafValues>
            1.780099273e-01 -4.195014536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 130 1 -1442709245 0 1192361991 622597 1375928591 168593419 -2049922439</internalNodes>
          <leafValues>
            2.083232254e-01 -3.859916627e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 131 727658351 2067997195 1082818568 -228752121 -1022936309 1363511327 1417945391 -707812477</internalNodes>
          <leafValues>
            2.049045712e-01 -4.720045626e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 132 -1959757195 1073152147 -2079290009 -2104254542 -1292158822 -809819717 -2137914281 -805797331</internalNodes>
          <leafValues>
            2.131711096e-01 -4.360502958e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 133 587225109 -471199532 150999114 397213715 -1550777839 -1549072245 34286091 535298827</internalNodes>
          <leafValues>
            1.821425557e-01 -4.739171267e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 134 1493302257 571412743 134433229 138543119 1140943855 285442739 101026599 236917215</internalNodes>
          <leafValues>
            2.762247622e-01 -3.569338024e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 135 -863621043 -1191641070 -788426417 -519794555 -1425688471 1225091139 -1066792448 460852153</internalNodes>
          <leafValues>
            2.646252513e-01 -3.350141943e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 136 101257555 697691548 -1744531016 1531829117 -1005016630 -1223524216 143362338 -35933725</internalNodes>
          <leafValues>
            2.306440920e-01 -4.062274694e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 137 1643859979 -536510040 1610692485 1980224393 324220459 -1413773102 -620133885 -138739992</internalNodes>
          <leafValues>
            1.894215941e-01 -4.655902386e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 138 1313345584 861569026 631308703 1065750786 151329530 -1166014328 136358143 707873706</internalNodes>
          <leafValues>
            2.972473204e-01 -3.172697425e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 139 377764757 1913263177 1375888429 1308959638 689035810 1135231109 541169719 52257147</internalNodes>
          <leafValues>
            3.075943589e-01 -3.125186861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 140 1127494247 -429424379 -1069446896 844759681 1617440889 850317443 906178629 -39972871</internalNodes>
          <leafValues>
            2.778519094e-01 -3.464784324e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 141 -935918070 172237195 -2146917884 1444229372 -758688425 -2092171136 -400502972 -393958404</internalNodes>
          <leafValues>
            3.117698729e-01 -3.051586151e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 142 -1797398391 919675153 318832651 18874523 -1425945943 -915469677 34023427 -609048432</internalNodes>
          <leafValues>
            2.283868641e-01 -4.171338379e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 12 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.205050468e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 143 -1467465648 -456458157 -2147411893 222237467 -1567903663 -1012400125 545461006 502536859</internalNodes>
          <leafValues>
            1.681764424e-01 -3.851632178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 144 18023171 328139019 33751040 1124532258 -2130567133 320536599 539172899 -1858174428</internalNodes>
          <leafValues>
            3.029848635e-01 -3.170969784e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 145 1393889333 -1640790527 268632065 -1504470016 -1291373939 -2086534782 944612037 -1214648436</internalNodes>
          <leafValues>
            2.088333815e-01 -3.796362877e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 146 150996129 -2080177702 -2118123515 1099866204 -334868721 -1477736144 -1934715883 -1769067028</internalNodes>
          <leafValues>
            1.915310174e-01 -3.773757219e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 147 -2138267297 1433339723 16777234 1582637962 -2146817281 565051479 -826669981 -1209039445</internalNodes>
          <leafValues>
            1.842241287e-01 -4.951929450e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 148 -393580416 1782263835 -2147385206 38013184 -987004893 -669081056 -1840835264 1098416348</internalNodes>
          <leafValues>
            3.129282594e-01 -2.725467682e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 149 55266013 542200517 2298 1691862429 831158833 31846530 -1060509865 -493307411</internalNodes>
          <leafValues>
            2.913901508e-01 -3.033983707e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 150 541728836 1090199562 25272458 302238534 690725034 1103577536 -763206884 1125937960</internalNodes>
          <leafValues>
            3.806872666e-01 -2.273516804e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 151 1982938479 1467940967 1649060106 1074231603 1221281925 64585858 711139897 433827935</internalNodes>
          <leafValues>
            2.215215117e-01 -3.922270536e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 152 642211108 -2044379129 1442993179 -1905131348 709694597 614523653 -1543150432 272121850</internalNodes>
          <leafValues>
            4.432298541e-01 -1.990082562e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 153 689516549 200970 285868096 269664649 -659466577 2032883721 -1700528300 -678286967</internalNodes>
          <leafValues>
            2.692903578e-01 -3.296751082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 154 1124227152 287345168 83968757 352913493 536871342 -1685454310 730549962 167772164</internalNodes>
          <leafValues>
            3.763450682e-01 -2.340074182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 155 206731741 1884205400 269338445 741867920 856430372 -1192197709 -2004248318 1384260516</internalNodes>
          <leafValues>
            3.244148791e-01 -2.811250389e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 156 -821988281 1170031307 58814857 1192960851 810136381 1225500685 1478156303 1561324143</internalNodes>
          <leafValues>
            2.411325127e-01 -3.891443014e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 157 -2068650925 692179013 -393241853 -1829557387 1477190895 193941129 -1400492485 -1934478612</internalNodes>
          <leafValues>
            2.806847394e-01 -3.349304795e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 158 345545536 413007966 -972778170 1960200192 881435382 -787693552 856243300 -1814839570</internalNodes>
          <leafValues>
            3.291647434e-01 -3.020170629e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 159 43909178 11665443 269484704 1941045775 808649393 1073973248 9117896 1463290221</internalNodes>
          <leafValues>
            2.946139276e-01 -3.137506545e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 13 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-1.044558525e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 160 -2113924668 -17428266 -916070442 -92844218 1361399920 819146963 -2146725744 903809465</internalNodes>
          <leafValues>
            2.193024307e-01 -3.222748935e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 161 -1878863578 1482953478 2688144 1200314573 893959 466960395 5178181 -1960130071</internalNodes>
          <leafValues>
            3.529818654e-01 -2.070649415e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 162 -1574021054 1095448016 1473830222 -2134459040 239208542 -466114269 -1194190732 5767232</internalNodes>
          <leafValues>
            3.321882188e-01 -2.819758058e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 163 -1598484167 1520255377 285332431 -947447865 2030199431 1078104149 -771259557 -209157752</internalNodes>
          <leafValues>
            2.496941686e-01 -3.883843422e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 164 239877917 -627525040 588552234 838893999 -1240772845 1636773922 -636892271 1999537966</internalNodes>
          <leafValues>
            2.793990076e-01 -2.946876884e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 165 -467634171 1078150148 1124196739 -1130542604 723682892 1545716964 -483679950 -1395296447</internalNodes>
          <leafValues>
            2.559705973e-01 -3.178278208e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 166 537511230 214278377 -1073437691 473451619 1883406182 107036899 -1731717465 275797237</internalNodes>
          <leafValues>
            3.283030689e-01 -2.427750528e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 167 -114035425 1564955861 -200690375 733999751 -246645932 1660141834 1090990640 108392351</internalNodes>
          <leafValues>
            2.461864799e-01 -3.410829008e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 168 608961247 -1042544708 1884050731 -1077084151 -384697423 -564494328 -914158693 -641300036</internalNodes>
          <leafValues>
            1.840241998e-01 -5.169124007e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 169 -2135211879 -1599995871 268501186 -1026817636 -1290633056 52922883 596215994 1998652335</internalNodes>
          <leafValues>
            2.023919225e-01 -3.901093602e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 170 -1979611643 67555781 25232331 168767636 185774987 -1333657011 -2144392667 67939020</internalNodes>
          <leafValues>
            3.397246301e-01 -2.515943050e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 171 992157119 1495171414 -159295604 1401272508 327956920 -108871511 143204103 1834426565</internalNodes>
          <leafValues>
            2.512884438e-01 -3.509671688e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 172 268456192 609737309 1565626624 -1002293752 822768450 10634134 2063628034 294140928</internalNodes>
          <leafValues>
            4.720574319e-01 -1.798475981e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 173 -1432857731 -237432559 956825632 1330058250 -1031623805 270106635 -1072961619 -1163851757</internalNodes>
          <leafValues>
            2.326902747e-01 -3.994107544e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 174 -994021119 1278399170 -1003425188 -763199440 -1735920425 836870816 -1601429340 798425739</internalNodes>
          <leafValues>
            2.493914068e-01 -3.554989100e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 175 140813060 -930963194 1073744198 1108898847 -2012639373 18415907 832129570 87313211</internalNodes>
          <leafValues>
            4.578278363e-01 -1.897148341e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 176 -1601367804 1582366728 1091203251 -165441497 -2001003960 2073780258 142770464 -181497483</internalNodes>
          <leafValues>
            3.285640478e-01 -2.645559311e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 14 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.055065155e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 177 756611 71696412 9048200 1283719180 151108367 -1320091514 -1983283061 -529005428</internalNodes>
          <leafValues>
            1.930735856e-01 -3.557692170e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 178 -1350550243 -1084645261 50860490 -1626205948 -1819641029 729836035 -1146831922 -1213725908</internalNodes>
          <leafValues>
            2.771674097e-01 -3.274034262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 179 290213569 18339074 -2146383810 -1904926332 1946443467 73168773 -1484605781 -1653949523</internalNodes>
          <leafValues>
            1.996432394e-01 -3.636597097e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 180 867791311 1951454017 454204812 628216525 61491362 -620034397 456296735 188464887</internalNodes>
          <leafValues>
            1.471942365e-01 -4.054769874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 181 1351496149 835500561 -1065250622 -1572793919 -1951092681 632977 -2104852473 2004394462</internalNodes>
          <leafValues>
            3.005054891e-01 -2.663779259e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 182 -1438639673 -1367211558 269844831 1347748611 420121359 -125173110 210651207 -951581696</internalNodes>
          <leafValues>
            1.850560904e-01 -3.646046817e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 183 16855168 -787930362 -2147417846 335609920 657578 2031288387 537469361 -494241908</internalNodes>
          <leafValues>
            2.823470533e-01 -2.771747112e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 184 202317 -271898603 -268183288 802672089 185166186 -1995767256 489026561 487775133</internalNodes>
          <leafValues>
            2.937267423e-01 -2.782614827e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 185 327161220 -1987127964 -176067372 -1033092666 -1962898312 -1797010237 302671914 74458392</internalNodes>
          <leafValues>
            3.935683668e-01 -2.315717489e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 186 -458042809 1439106134 572670213 -789237389 539198095 1900379842 1915480465 -809599795</internalNodes>
          <leafValues>
            2.052033246e-01 -4.628857672e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 187 -1118299868 -817343675 320017290 1847186206 461906860 1442874564 319711317 1051464448</internalNodes>
          <leafValues>
            3.482605815e-01 -2.507432103e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 188 1582421149 -658242825 -2147418111 1125913155 -1026765787 1073741833 2060163336 -505546033</internalNodes>
          <leafValues>
            1.697227061e-01 -5.170596242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 189 -1869331353 -734707243 -801024702 201855431 1958846914 1103134904 822326149 -1164324892</internalNodes>
          <leafValues>
            2.333393246e-01 -3.472337127e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 190 -2113615729 -766500833 1145798726 1271218243 276900347 -204797944 218865771 356332855</internalNodes>
          <leafValues>
            2.530188262e-01 -3.346773684e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 191 727758881 1266680593 1879114052 1548489422 -651665228 -1202519302 1879842816 -2146901100</internalNodes>
          <leafValues>
            3.847969770e-01 -2.328039408e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 192 265290305 -414053027 1228961626 252157213 -1337944523 -1355085758 26807049 363743564</internalNodes>
          <leafValues>
            3.109821975e-01 -2.934812605e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 193 482948167 98384 289751976 2115686495 -1324586940 856072416 -787520861 1465298093</internalNodes>
          <leafValues>
            2.960225940e-01 -2.976110578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 194 -1953240055 822442247 1896271874 252705671 -2122192112 -794642345 1210632721 3323929</internalNodes>
          <leafValues>
            3.439884782e-01 -2.476483285e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 15 -->
    <_>
      <maxWeakCount>16</maxWeakCount>
      <stageThreshold>-9.169071317e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 195 -535988217 -1845538553 17891587 169218563 1342877744 588947457 1528959871 1945006979</internalNodes>
          <leafValues>
            1.259979159e-01 -4.535519183e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 196 10092698 277020674 65698 -1441393 596344907 -1056735190 145465836 -674166293</internalNodes>
          <leafValues>
            2.671035826e-01 -3.560108542e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 197 33633667 -1992191983 198671 -591114979 -1040125293 -113946601 -1190321073 -1248042507</internalNodes>
          <leafValues>
            1.965740472e-01 -3.613080978e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 198 614554947 -536182784 -2113208320 -1426176921 973316672 1480711346 -1181510861 641040182</internalNodes>
          <leafValues>
            3.388638198e-01 -2.204812616e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 199 1140912836 -2030042614 4313362 36929696 117473591 335585858 27996810 490733764</internalNodes>
          <leafValues>
            3.201004565e-01 -2.856837511e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 200 -849910273 -884581283 22512079 1121338195 -1467383953 -1844756304 1800792959 1199006775</internalNodes>
          <leafValues>
            3.065964282e-01 -2.534656525e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 201 268515733 -1610542426 1560350606 134227090 268854241 1905755269 486091552 544737540</internalNodes>
          <leafValues>
            3.625744581e-01 -2.331933975e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 202 761540605 -338819053 352638471 1168016147 -489141808 -1396538215 -1576409056 -1485721350</internalNodes>
          <leafValues>
            2.263222486e-01 -3.705014288e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 203 -1181360879 -557559725 -2121169530 -1123012460 -2113668259 1828809218 117449610 2143369372</internalNodes>
          <leafValues>
            2.249571830e-01 -3.597472310e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 204 -2058697250 7045252 -2147442440 818250135 805764711 818970689 -662179743 515131892</internalNodes>
          <leafValues>
            2.919658124e-01 -2.869883478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 205 1331558383 348324390 574717992 33767970 554262699 -1585420286 1359553171 -1289768965</internalNodes>
          <leafValues>
            1.697549969e-01 -5.439165831e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 206 -1675741101 502727037 1478178319 314815831 -131528661 1526245571 101463775 -1155135814</internalNodes>
          <leafValues>
            1.987738013e-01 -4.323090017e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 207 662843198 -1218199229 277872784 1922102531 831219751 184847126 -1147521001 -1618474087</internalNodes>
          <leafValues>
            2.224329561e-01 -3.697553277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 208 463108 444863130 1354776653 874907397 764065550 -95874941 319351559 107613458</internalNodes>
          <leafValues>
            3.634173274e-01 -2.380355746e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 209 4403201 1599574275 268632478 -83881648 51096283 1641586697 -1601646372 -134484561</internalNodes>
          <leafValues>
            1.252656281e-01 -6.907476187e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 210 298996113 -749358049 285611373 92741635 75610554 -460535789 345769984 207323582</internalNodes>
          <leafValues>
            2.197718024e-01 -3.766165376e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 16 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.122392297e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 211 -2110300042 341594439 -1068465780 1626804611 -1877403455 17465619 51990583 925112163</internalNodes>
          <leafValues>
            2.143884897e-01 -3.232863247e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 212 -1717735144 619631039 -1827598080 -1124928991 1051243302 841269416 1352941400 866663204</internalNodes>
          <leafValues>
            4.269219935e-01 -1.268296242e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 213 -1459608271 -828440421 16843009 -1899691768 -1323123741 652286010 50725009 -615645009</internalNodes>
          <leafValues>
            9.972486645e-02 -4.707297087e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 214 -999989949 2089606578 -733690533 -1214574393 673445854 1929043202 -1129154633 -1344422806</internalNodes>
          <leafValues>
            2.244780213e-01 -4.660642445e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 215 144684893 -930062123 1342570818 -1073031730 -1987141067 -2036796582 -779660059 -1023274651</internalNodes>
          <leafValues>
            1.855435669e-01 -3.650979996e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 216 -963722489 -1853411321 -628965238 -202174176 -1555865333 -360242431 -1563713299 -753084405</internalNodes>
          <leafValues>
            2.017950565e-01 -4.520227611e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 217 593002303 1062322327 1372427238 1858668657 1900106621 314769848 152390437 34611509</internalNodes>
          <leafValues>
            4.396118522e-01 -1.745724082e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 218 -1551020563 -1835546673 -1056924349 1720947997 -1570642621 -1737940957 -1019392089 -1223607313</internalNodes>
          <leafValues>
            1.462009400e-01 -4.762529433e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 219 1595898559 872481079 -2124348519 156173647 -2119620353 960170424 1896528667 56566207</internalNodes>
          <leafValues>
            1.928675473e-01 -4.370648861e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 220 218397488 1020867653 -2130706164 856295768 -1446251548 -838292759 -1559945076 -1939559666</internalNodes>
          <leafValues>
            2.400511950e-01 -3.413940668e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 221 -247219377 1368195075 1224835202 1091665986 -1953889665 44564744 -2119030174 1474276203</internalNodes>
          <leafValues>
            1.548847705e-01 -4.992534816e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 222 202647577 1251955024 167902485 -1504640240 -1157012736 9046032 1001024258 88091184</internalNodes>
          <leafValues>
            4.586247504e-01 -1.918748319e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 223 4670481 215827351 23285837 134574955 34523210 1888355024 1780526116 473123305</internalNodes>
          <leafValues>
            3.744297028e-01 -2.142724246e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 224 646095104 277623059 1082790410 1388499754 -804838781 1111982091 -795344728 176169504</internalNodes>
          <leafValues>
            4.356729984e-01 -2.067967653e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 225 285420750 577558 1090740547 -1034403501 1921192236 -868336658 -670348286 -1080128052</internalNodes>
          <leafValues>
            2.714909315e-01 -3.435528874e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 226 355414615 457790531 538300661 1429049614 35588173 -351797079 -1996387446 1216835731</internalNodes>
          <leafValues>
            2.105832845e-01 -4.007891119e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 227 -79186453 1967079680 -2130538002 1101701525 1040810155 142643398 813800043 1464430903</internalNodes>
          <leafValues>
            2.258019000e-01 -3.960092366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 228 -1781063100 -1031425193 -1937766394 580301773 1451737159 -711781877 637712406 -1761733072</internalNodes>
          <leafValues>
            3.585143685e-01 -2.519569099e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 17 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-1.172299623e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 229 814874607 -1924828847 1343309647 -73186479 -268242206 -507076387 -2078487769 -1080103475</internalNodes>
          <leafValues>
            8.218759298e-02 -5.717647076e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 230 -652541689 1715806563 -2147287030 1645347338 -384621821 145727912 -1207758057 -141239848</internalNodes>
          <leafValues>
            3.062603772e-01 -2.593651116e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 231 202680613 115066733 -1416281463 -1027521659 832028915 545299843 -1715010925 -607142913</internalNodes>
          <leafValues>
            1.513122469e-01 -4.143443406e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 232 -2112659262 1929709319 344219 -1958579601 541020417 59265419 2034957821 -13740772</internalNodes>
          <leafValues>
            2.846135795e-01 -2.787083685e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 233 276897759 -582905067 -2146319224 162070572 988549559 -1327693695 288979487 930368255</internalNodes>
          <leafValues>
            2.430975288e-01 -3.069847822e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 234 223090685 1258964033 100733454 1511395614 -1533214459 -477625456 595824420 1933287724</internalNodes>
          <leafValues>
            2.317720950e-01 -3.230734766e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 235 920809565 -345042925 -1073386357 -782259944 -1299506509 -1065208143 -1518678397 -281312297</internalNodes>
          <leafValues>
            1.893477291e-01 -4.455712140e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 236 1925704814 1647280648 -1052666621 -1012477406 178414508 1625496226 -185056742 505944729</internalNodes>
          <leafValues>
            2.545751333e-01 -3.025369644e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 237 16777222 -2143223807 524295 1089478825 553844751 185204744 720898 -502123588</internalNodes>
          <leafValues>
            2.650094628e-01 -2.881830037e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 238 808472821 -1594753013 65666 1921847563 -1556930528 813891595 696986338 1149567135</internalNodes>
          <leafValues>
            3.596145809e-01 -2.421043366e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 239 291256531 240603399 1142191447 -369006509 2072449258 -414310334 -1752438583 -1491457732</internalNodes>
          <leafValues>
            2.148506045e-01 -3.954014182e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 240 1629182475 707539849 -1051967105 -588758765 -960413110 1109981383 -528259802 -1210184197</internalNodes>
          <leafValues>
            1.960989535e-01 -4.590040743e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 241 1448595285 1213649039 -1067390700 1854837362 -1576449692 285442187 -1146987840 -1384195824</internalNodes>
          <leafValues>
            2.509566545e-01 -3.271907866e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 242 4437 -1391636262 1179675 -1676394485 -671081901 -939456382 134809699 488671914</internalNodes>
          <leafValues>
            2.978709638e-01 -2.820827663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 243 -1228120746 -1430185984 17170820 442115349 -1168222207 1150013570 1751673025 389581373</internalNodes>
          <leafValues>
            3.147532344e-01 -2.786580622e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 244 10748791 1321946637 -1052726968 1716339259 294482811 -2086989694 159940770 1472292964</internalNodes>
          <leafValues>
            3.317099214e-01 -2.709292769e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 245 -1885260244 799240320 -335488187 39004625 586493969 1286544163 -460572926 -2071917561</internalNodes>
          <leafValues>
            3.635891080e-01 -2.508603930e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 246 50387760 1393934837 -2146299233 488071622 76069314 -394033151 9028350 202734399</internalNodes>
          <leafValues>
            2.716050744e-01 -3.338513076e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 18 -->
    <_>
      <maxWeakCount>18</maxWeakCount>
      <stageThreshold>-9.154652953e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 247 -1073381341 1415545091 65546 1936982062 -1073446613 17547271 -1439057781 -1281644101</internalNodes>
          <leafValues>
            6.226469576e-02 -6.620583534e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 248 277544975 274399237 34537482 119209993 327352327 1125253134 50528267 -8478072</internalNodes>
          <leafValues>
            2.432215512e-01 -4.014545083e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 249 463089785 -2122231482 -828877661 -1903308195 1826291803 595738752 -16614655 -698484262</internalNodes>
          <leafValues>
            2.158976048e-01 -3.408651948e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 250 441035331 1980339903 -230059389 -913658067 -2082748909 1694597377 1677443862 -140565729</internalNodes>
          <leafValues>
            1.669531167e-01 -4.146930277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 251 33888910 -514457161 10 -928251763 -1549620293 1128476855 53543819 236519644</internalNodes>
          <leafValues>
            1.881582588e-01 -3.636170924e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 252 -2105716929 2094338571 135814347 -15943801 -1439555069 -1837025055 -1555461301 -177143812</internalNodes>
          <leafValues>
            2.628231645e-01 -3.085736334e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 253 660608320 602538320 22121864 227605 -1607270382 1890780035 838307030 1112834161</internalNodes>
          <leafValues>
            3.747702241e-01 -2.398024648e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 254 246380383 -656660973 -2124356291 -480575119 -402602660 -1805418169 1005824665 -1611954995</internalNodes>
          <leafValues>
            1.695944816e-01 -5.066037178e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 255 -2130509401 -1778253808 1074066164 579814481 -205241473 1208616979 1895722570 -353611016</internalNodes>
          <leafValues>
            2.449372858e-01 -3.144843280e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 256 -1002027141 1571492195 1191986035 2099593286 185350655 -1189080951 -1932870657 -305687293</internalNodes>
          <leafValues>
            1.150031388e-01 -5.742448568e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 257 633547073 -1874669498 1721114934 -1762902780 1145325270 1901964 -358521676 1010049072</internalNodes>
          <leafValues>
            4.808858335e-01 -1.670503318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 258 1250182764 1312633420 -1287630561 1249942359 1885627227 -1065768377 1753494942 -872938756</internalNodes>
          <leafValues>
            2.673089504e-01 -3.038334548e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 259 298078101 1228034652 8400910 118161670 46686937 288860171 121151 96145455</internalNodes>
          <leafValues>
            2.508296669e-01 -3.249912262e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 260 73422604 537416466 -767454644 6553729 26342780 1880334473 -1089832654 649530533</internalNodes>
          <leafValues>
            3.979691267e-01 -2.057885379e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 261 1362171899 -141453097 470094093 723882703 1086911663 -377405309 1628505455 406265183</internalNodes>
          <leafValues>
            2.016253322e-01 -4.106713235e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 262 601293275 -1505480589 268472396 180868126 -1148698105 1079005763 16792129 -1090635990</internalNodes>
          <leafValues>
            3.055922687e-01 -2.745020986e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 263 268457055 1073758467 128 1309540359 -2013162687 1745051911 185443075 1730192252</internalNodes>
          <leafValues>
            3.118371964e-01 -2.679199278e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 264 251864248 713117301 1367952278 688784200 1623272545 1715666953 44064834 1080959148</internalNodes>
          <leafValues>
            4.604065418e-01 -1.939958483e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 19 -->
    <_>
      <maxWeakCount>17</maxWeakCount>
      <stageThreshold>-9.543300867e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 265 -2141952700 -2131894162 5508142 1859114119 -1338956281 -2113892329 840732421 -1262715663</internalNodes>
          <leafValues>
            2.361484617e-01 -2.932195663e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 266 -1504689959 -65411 8716295 1397953305 -1423257165 -2129428200 -1390872270 -1074152817</internalNodes>
          <leafValues>
            2.477295846e-01 -4.561347961e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 267 -1061150713 319619329 16846859 1845624832 -1852599347 1322188937 -2013015261 -538266312</internalNodes>
          <leafValues>
            2.076496482e-01 -3.361349106e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 268 348360958 -1847606692 -1476165106 -1937043236 138413568 -246937076 -402126590 -2008134916</internalNodes>
          <leafValues>
            2.010768950e-01 -3.316447139e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 269 -1167621945 -119861098 1368236566 1384751297 -387239377 -237789016 -481791091 -81681925</internalNodes>
          <leafValues>
            1.350082308e-01 -4.916871190e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 270 2077056846 1209221393 -802947058 -1015736056 290181171 260670114 151535903 71384871</internalNodes>
          <leafValues>
            3.186208606e-01 -2.323575467e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 271 -2124164984 -1862012667 -301612798 -1068070960 1757627213 207488898 -1939030026 -1133503541</internalNodes>
          <leafValues>
            2.980780602e-01 -2.608031631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 272 1128947844 17072271 755073056 -1554906958 587899476 -2147278205 -1459232650 1583089820</internalNodes>
          <leafValues>
            3.366368115e-01 -2.400075495e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 273 232353817 1558022234 742451 2109900945 -1186352293 -132939743 -1828486755 -695498019</internalNodes>
          <leafValues>
            1.804516912e-01 -4.452003837e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 274 557680069 -118259617 1124171795 -1077902438 -499054355 -233185229 50658123 -1306723443</internalNodes>
          <leafValues>
            2.175019532e-01 -3.736045659e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 275 167796820 1766789392 -1744825948 1075054656 201467924 120686890 210246660 11545661</internalNodes>
          <leafValues>
            4.934802353e-01 -1.886005551e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 276 76617201 -1789429687 135611848 756088968 -1719441425 -1836250999 476610870 1293908959</internalNodes>
          <leafValues>
            2.910221815e-01 -2.979642451e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 277 7347236 -2121713629 -876568316 -1581105808 -2103983931 136945669 -1059614180 962598240</internalNodes>
          <leafValues>
            4.126485288e-01 -2.122698277e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 278 1057511749 1143603456 284267 -493402013 8022628 -642985117 -1054131613 -326373034</internalNodes>
          <leafValues>
            2.213037163e-01 -3.958017230e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 279 51052803 1083047955 34078978 20643847 570630307 1082785803 167911723 -1956830678</internalNodes>
          <leafValues>
            1.596566141e-01 -5.633769631e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 280 542047906 -2080653075 -1874816694 -1810235276 1393488144 1895989309 -880647677 -2039594155</internalNodes>
          <leafValues>
            3.403253853e-01 -2.703423798e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 281 22237890 80937203 -1878461604 -569880320 2022226941 -1288470340 -1199359618 -1243739253</internalNodes>
          <leafValues>
            2.519578338e-01 -3.661436439e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rect>
        9 3 5 9</rect></_>
    <_>
      <rect>
        4 13 1 4</rect></_>
    <_>
      <rect>
        0 1 8 11</rect></_>
    <_>
      <rect>
        16 17 1 2</rect></_>
    <_>
      <rect>
        2 0 6 7</rect></_>
    <_>
      <rect>
        3 11 6 8</rect></_>
    <_>
      <rect>
        16 15 2 3</rect></_>
    <_>
      <rect>
        11 1 4 5</rect></_>
    <_>
      <rect>
        0 9 2 6</rect></_>
    <_>
      <rect>
        0 1 5 7</rect></_>
    <_>
      <rect>
        2 7 7 7</rect></_>
    <_>
      <rect>
        0 3 8 5</rect></_>
    <_>
      <rect>
        2 5 3 8</rect></_>
    <_>
      <rect>
        0 18 8 6</rect></_>
    <_>
      <rect>
        14 17 1 2</rect></_>
    <_>
      <rect>
        1 2 4 5</rect></_>
    <_>
      <rect>
        2 7 6 7</rect></_>
    <_>
      <rect>
        0 0 7 7</rect></_>
    <_>
      <rect>
        3 17 1 1</rect></_>
    <_>
      <rect>
        0 8 8 8</rect></_>
    <_>
      <rect>
        2 24 7 4</rect></_>
    <_>
      <rect>
        2 15 2 3</rect></_>
    <_>
      <rect>
        6 7 5 6</rect></_>
    <_>
      <rect>
        0 0 8 3</rect></_>
    <_>
      <rect>
        12 20 4 2</rect></_>
    <_>
      <rect>
        9 0 5 6</rect></_>
    <_>
      <rect>
        18 7 2 5</rect></_>
    <_>
      <rect>
        0 4 5 6</rect></_>
    <_>
      <rect>
        7 17 1 1</rect></_>
    <_>
      <rect>
        1 16 4 6</rect></_>
    <_>
      <rect>
        0 0 8 12</rect></_>
    <_>
      <rect>
        3 18 7 6</rect></_>
    <_>
      <rect>
        0 5 1 1</rect></_>
    <_>
      <rect>
        11 13 1 2</rect></_>
    <_>
      <rect>
        0 1 4 6</rect></_>
    <_>
      <rect>
        19 19 1 1</rect></_>
    <_>
      <rect>
        6 0 4 4</rect></_>
    <_>
      <rect>
        3 11 6 5</rect></_>
    <_>
      <rect>
        9 24 3 3</rect></_>
    <_>
      <rect>
        12 6 4 4</rect></_>
    <_>
      <rect>
        6 5 4 5</rect></_>
    <_>
      <rect>
        0 24 7 4</rect></_>
    <_>
      <rect>
        0 10 4 5</rect></_>
    <_>
      <rect>
        12 19 2 2</rect></_>
    <_>
      <rect>
        12 0 4 4</rect></_>
    <_>
      <rect>
        2 6 4 5</rect></_>
    <_>
      <rect>
        4 19 1 1</rect></_>
    <_>
      <rect>
        6 0 1 1</rect></_>
    <_>
      <rect>
        8 1 5 6</rect></_>
    <_>
      <rect>
        4 21 2 2</rect></_>
    <_>
      <rect>
        8 21 4 5</rect></_>
    <_>
      <rect>
        5 7 5 6</rect></_>
    <_>
      <rect>
        0 4 8 4</rect></_>
    <_>
      <rect>
        2 0 7 7</rect></_>
    <_>
      <rect>
        0 20 5 5</rect></_>
    <_>
      <rect>
        21 3 1 2</rect></_>
    <_>
      <rect>
        1 12 1 1</rect></_>
    <_>
      <rect>
        3 15 6 5</rect></_>
    <_>
      <rect>
        0 6 8 6</rect></_>
    <_>
      <rect>
        6 1 4 5</rect></_>
    <_>
      <rect>
        6 0 6 7</rect></_>
    <_>
      <rect>
        11 17 2 1</rect></_>
    <_>
      <rect>
        5 20 4 3</rect></_>
    <_>
      <rect>
        5 0 5 3</rect></_>
    <_>
      <rect>
        9 10 1 1</rect></_>
    <_>
      <rect>
        3 27 5 3</rect></_>
    <_>
      <rect>
        12 27 3 3</rect></_>
    <_>
      <rect>
        8 2 5 11</rect></_>
    <_>
      <rect>
        1 0 4 5</rect></_>
    <_>
      <rect>
        3 13 4 4</rect></_>
    <_>
      <rect>
        0 3 5 5</rect></_>
    <_>
      <rect>
        17 19 1 1</rect></_>
    <_>
      <rect>
        12 22 3 3</rect></_>
    <_>
      <rect>
        0 1 5 11</rect></_>
    <_>
      <rect>
        0 23 3 2</rect></_>
    <_>
      <rect>
        10 0 4 5</rect></_>
    <_>
      <rect>
        2 1 3 3</rect></_>
    <_>
      <rect>
        12 16 3 1</rect></_>
    <_>
      <rect>
        2 23 5 4</rect></_>
    <_>
      <rect>
        9 3 1 1</rect></_>
    <_>
      <rect>
        13 9 3 3</rect></_>
    <_>
      <rect>
        19 0 1 1</rect></_>
    <_>
      <rect>
        20 11 1 1</rect></_>
    <_>
      <rect>
        3 6 5 6</rect></_>
    <_>
      <rect>
        15 22 3 3</rect></_>
    <_>
      <rect>
        1 7 4 3</rect></_>
    <_>
      <rect>
        8 28 1 1</rect></_>
    <_>
      <rect>
        1 0 1 1</rect></_>
    <_>
      <rect>
        2 0 7 5</rect></_>
    <_>
      <rect>
        11 9 4 4</rect></_>
    <_>
      <rect>
        4 16 6 3</rect></_>
    <_>
      <rect>
        0 1 6 7</rect></_>
    <_>
      <rect>
        3 26 4 2</rect></_>
    <_>
      <rect>
        0 10 8 7</rect></_>
    <_>
      <rect>
        1 3 3 5</rect></_>
    <_>
      <rect>
        6 27 5 3</rect></_>
    <_>
      <rect>
        14 16 3 2</rect></_>
    <_>
      <rect>
        0 14 4 2</rect></_>
    <_>
      <rect>
        12 7 4 7</rect></_>
    <_>
      <rect>
        6 7 5 7</rect></_>
    <_>
      <rect>
        16 0 1 1</rect></_>
    <_>
      <rect>
        18 8 2 5</rect></_>
    <_>
      <rect>
        0 0 5 6</rect></_>
    <_>
      <rect>
        11 15 1 1</rect></_>
    <_>
      <rect>
        0 2 8 5</rect></_>
    <_>
      <rect>
        9 1 5 7</rect></_>
    <_>
      <rect>
        0 3 2 6</rect></_>
    <_>
      <rect>
        0 26 5 3</rect></_>
    <_>
      <rect>
        0 2 7 4</rect></_>
    <_>
      <rect>
        15 2 3 5</rect></_>
    <_>
      <rect>
        0 10 3 5</rect></_>
    <_>
      <rect>
        4 4 4 5</rect></_>
    <_>
      <rect>
        9 6 5 5</rect></_>
    <_>
      <rect>
        2 13 3 2</rect></_>
    <_>
      <rect>
        17 22 1 1</rect></_>
    <_>
      <rect>
        3 15 5 2</rect></_>
    <_>
      <rect>
        0 10 7 3</rect></_>
    <_>
      <rect>
        15 27 3 3</rect></_>
    <_>
      <rect>
        8 24 2 3</rect></_>
    <_>
      <rect>
        1 3 1 1</rect></_>
    <_>
      <rect>
        2 3 7 5</rect></_>
    <_>
      <rect>
        18 10 2 6</rect></_>
    <_>
      <rect>
        7 2 5 4</rect></_>
    <_>
      <rect>
        9 4 5 5</rect></_>
    <_>
      <rect>
        0 25 3 2</rect></_>
    <_>
      <rect>
        2 0 5 6</rect></_>
    <_>
      <rect>
        0 21 8 5</rect></_>
    <_>
      <rect>
        15 18 2 2</rect></_>
    <_>
      <rect>
        0 21 4 1</rect></_>
    <_>
      <rect>
        12 0 4 5</rect></_>
    <_>
      <rect>
        0 12 8 8</rect></_>
    <_>
      <rect>
        10 25 2 2</rect></_>
    <_>
      <rect>
        3 7 6 4</rect></_>
    <_>
      <rect>
        4 15 6 2</rect></_>
    <_>
      <rect>
        4 17 1 1</rect></_>
    <_>
      <rect>
        1 5 4 5</rect></_>
    <_>
      <rect>
        2 11 2 2</rect></_>
    <_>
      <rect>
        5 0 3 3</rect></_>
    <_>
      <rect>
        4 0 1 1</rect></_>
    <_>
      <rect>
        14 22 1 1</rect></_>
    <_>
      <rect>
        14 5 3 4</rect></_>
    <_>
      <rect>
        0 23 2 4</rect></_>
    <_>
      <rect>
        12 12 4 4</rect></_>
    <_>
      <rect>
        4 14 5 2</rect></_>
    <_>
      <rect>
        6 3 6 11</rect></_>
    <_>
      <rect>
        2 20 4 3</rect></_>
    <_>
      <rect>
        9 0 5 3</rect></_>
    <_>
      <rect>
        9 20 4 3</rect></_>
    <_>
      <rect>
        1 8 4 4</rect></_>
    <_>
      <rect>
        2 26 3 3</rect></_>
    <_>
      <rect>
        12 11 3 3</rect></_>
    <_>
      <rect>
        16 17 1 1</rect></_>
    <_>
      <rect>
        9 5 4 5</rect></_>
    <_>
      <rect>
        0 1 3 6</rect></_>
    <_>
      <rect>
        11 0 1 1</rect></_>
    <_>
      <rect>
        18 9 2 3</rect></_>
    <_>
      <rect>
        8 4 1 1</rect></_>
    <_>
      <rect>
        7 1 4 6</rect></_>
    <_>
      <rect>
        4 8 3 3</rect></_>
    <_>
      <rect>
        4 12 5 5</rect></_>
    <_>
      <rect>
        15 5 3 4</rect></_>
    <_>
      <rect>
        0 13 2 6</rect></_>
    <_>
      <rect>
        4 4 5 5</rect></_>
    <_>
      <rect>
        6 9 4 3</rect></_>
    <_>
      <rect>
        11 6 4 3</rect></_>
    <_>
      <rect>
        3 0 7 6</rect></_>
    <_>
      <rect>
        7 0 4 4</rect></_>
    <_>
      <rect>
        21 29 1 1</rect></_>
    <_>
      <rect>
        2 30 5 2</rect></_>
    <_>
      <rect>
        2 15 6 3</rect></_>
    <_>
      <rect>
        0 15 2 3</rect></_>
    <_>
      <rect>
        18 11 1 1</rect></_>
    <_>
      <rect>
        12 27 4 3</rect></_>
    <_>
      <rect>
        5 11 5 3</rect></_>
    <_>
      <rect>
        0 5 3 4</rect></_>
    <_>
      <rect>
        15 22 1 1</rect></_>
    <_>
      <rect>
        0 2 6 2</rect></_>
    <_>
      <rect>
        0 5 2 7</rect></_>
    <_>
      <rect>
        8 27 5 2</rect></_>
    <_>
      <rect>
        9 0 4 6</rect></_>
    <_>
      <rect>
        19 13 1 1</rect></_>
    <_>
      <rect>
        0 6 4 5</rect></_>
    <_>
      <rect>
        9 0 4 2</rect></_>
    <_>
      <rect>
        0 17 4 5</rect></_>
    <_>
      <rect>
        18 3 2 2</rect></_>
    <_>
      <rect>
        6 2 6 5</rect></_>
    <_>
      <rect>
        3 0 7 7</rect></_>
    <_>
      <rect>
        15 22 3 2</rect></_>
    <_>
      <rect>
        6 21 3 5</rect></_>
    <_>
      <rect>
        18 6 2 5</rect></_>
    <_>
      <rect>
        5 18 1 1</rect></_>
    <_>
      <rect>
        0 13 3 3</rect></_>
    <_>
      <rect>
        14 1 3 3</rect></_>
    <_>
      <rect>
        2 5 3 3</rect></_>
    <_>
      <rect>
        21 27 1 1</rect></_>
    <_>
      <rect>
        17 15 2 3</rect></_>
    <_>
      <rect>
        4 14 5 4</rect></_>
    <_>
      <rect>
        0 10 2 4</rect></_>
    <_>
      <rect>
        0 0 8 6</rect></_>
    <_>
      <rect>
        0 6 5 6</rect></_>
    <_>
      <rect>
        0 29 1 1</rect></_>
    <_>
      <rect>
        0 9 2 3</rect></_>
    <_>
      <rect>
        8 8 5 3</rect></_>
    <_>
      <rect>
        9 27 4 3</rect></_>
    <_>
      <rect>
        0 24 4 4</rect></_>
    <_>
      <rect>
        6 21 2 3</rect></_>
    <_>
      <rect>
        4 8 5 3</rect></_>
    <_>
      <rect>
        9 24 5 3</rect></_>
    <_>
      <rect>
        0 0 2 3</rect></_>
    <_>
      <rect>
        6 17 4 4</rect></_>
    <_>
      <rect>
        1 15 2 1</rect></_>
    <_>
      <rect>
        17 19 2 2</rect></_>
    <_>
      <rect>
        14 25 3 3</rect></_>
    <_>
      <rect>
        0 15 5 2</rect></_>
    <_>
      <rect>
        0 2 7 5</rect></_>
    <_>
      <rect>
        2 4 3 4</rect></_>
    <_>
      <rect>
        5 3 5 7</rect></_>
    <_>
      <rect>
        4 29 1 1</rect></_>
    <_>
      <rect>
        6 1 4 4</rect></_>
    <_>
      <rect>
        2 18 1 1</rect></_>
    <_>
      <rect>
        6 30 4 2</rect></_>
    <_>
      <rect>
        12 15 2 2</rect></_>
    <_>
      <rect>
        6 27 6 3</rect></_>
    <_>
      <rect>
        21 6 1 1</rect></_>
    <_>
      <rect>
        8 8 4 5</rect></_>
    <_>
      <rect>
        0 0 4 6</rect></_>
    <_>
      <rect>
        21 0 1 1</rect></_>
    <_>
      <rect>
        12 13 1 1</rect></_>
    <_>
      <rect>
        17 24 2 3</rect></_>
    <_>
      <rect>
        2 0 4 5</rect></_>
    <_>
      <rect>
        18 10 2 5</rect></_>
    <_>
      <rect>
        8 29 2 2</rect></_>
    <_>
      <rect>
        18 11 2 8</rect></_>
    <_>
      <rect>
        1 14 1 1</rect></_>
    <_>
      <rect>
        1 9 4 2</rect></_>
    <_>
      <rect>
        8 9 5 3</rect></_>
    <_>
      <rect>
        10 6 4 5</rect></_>
    <_>
      <rect>
        0 6 6 10</rect></_>
    <_>
      <rect>
        1 14 7 3</rect></_>
    <_>
      <rect>
        0 0 4 3</rect></_>
    <_>
      <rect>
        1 0 5 7</rect></_>
    <_>
      <rect>
        16 30 2 2</rect></_>
    <_>
      <rect>
        2 22 7 4</rect></_>
    <_>
      <rect>
        12 7 4 3</rect></_>
    <_>
      <rect>
        16 0 2 3</rect></_>
    <_>
      <rect>
        4 5 6 4</rect></_>
    <_>
      <rect>
        15 0 1 1</rect></_>
    <_>
      <rect>
        11 11 4 7</rect></_>
    <_>
      <rect>
        2 0 6 12</rect></_>
    <_>
      <rect>
        7 4 3 2</rect></_>
    <_>
      <rect>
        10 28 2 2</rect></_>
    <_>
      <rect>
        4 16 3 2</rect></_>
    <_>
      <rect>
        7 1 3 3</rect></_>
    <_>
      <rect>
        2 7 6 4</rect></_>
    <_>
      <rect>
        1 3 6 6</rect></_>
    <_>
      <rect>
        0 20 2 2</rect></_>
    <_>
      <rect>
        0 0 1 1</rect></_>
    <_>
      <rect>
        8 1 4 6</rect></_>
    <_>
      <rect>
        7 6 4 4</rect></_>
    <_>
      <rect>
        6 21 1 1</rect></_>
    <_>
      <rect>
        0 4 2 5</rect></_>
    <_>
      <rect>
        19 11 1 1</rect></_>
    <_>
      <rect>
        16 24 2 3</rect></_>
    <_>
      <rect>
        8 18 4 6</rect></_>
    <_>
      <rect>
        5 28 3 2</rect></_>
    <_>
      <rect>
        7 0 3 4</rect></_>
    <_>
      <rect>
        11 14 4 2</rect></_>
    <_>
      <rect>
        15 10 3 6</rect></_>
    <_>
      <rect>
        0 13 1 3</rect></_>
    <_>
      <rect>
        13 11 3 3</rect></_>
    <_>
      <rect>
        11 14 1 1</rect></_>
    <_>
      <rect>
        5 0 4 6</rect></_>
    <_>
      <rect>
        2 8 5 5</rect></_>
    <_>
      <rect>
        1 12 5 2</rect></_>
    <_>
      <rect>
        15 10 3 4</rect></_>
    <_>
      <rect>
        6 20 4 2</rect></_>
    <_>
      <rect>
        2 13 1 1</rect></_>
    <_>
      <rect>
        5 3 5 6</rect></_>
    <_>
      <rect>
        0 3 8 3</rect></_>
    <_>
      <rect>
        0 1 8 10</rect></_>
    <_>
      <rect>
        0 30 3 2</rect></_>
    <_>
      <rect>
        1 7 2 3</rect></_>
  </features>
</cascade>
</opencv_storage>
