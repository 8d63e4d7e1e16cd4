<?xml version="1.0"?>
<!-- MB-LBP cascade written by richmap train-detector; loads in OpenCV's cv::CascadeClassifier. -->
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>LBP</featureType>
  <height>36</height>
  <width>18</width>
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
  <stageNum>11</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.332768917e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 1114119 196619 721035 537068323 65807 35782915 200735 587145215</internalNodes>
          <leafValues>
            9.018944502e-01 -7.606022358e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 0 32768 65 0 0 0 0 -2147483520</internalNodes>
          <leafValues>
            6.564199328e-01 -8.238166571e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 420509497 -1080862669 -1848534027 -2894551 1090685823 -1358327645 1025886035 1068522768</internalNodes>
          <leafValues>
            6.511420012e-01 -7.076188326e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-9.217747450e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 3 33 34799625 65539 35065883 9175083 554237961 1639179 389618047</internalNodes>
          <leafValues>
            8.950276375e-01 -7.324083447e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 0 0 64 0 32768 0 0 -2147450880</internalNodes>
          <leafValues>
            5.328094959e-01 -8.180159330e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 288365055 1284862233 857249279 1812263165 -2087085825 1892255993 -1199530241 213394164</internalNodes>
          <leafValues>
            6.583994031e-01 -7.257230878e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 5 599045 50528259 -2012937981 707739907 154075139 143329546 135137287 536706837</internalNodes>
          <leafValues>
            8.819072247e-01 -3.519841135e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 499703749 -4923359 -1072578496 -536870912 -2013205504 1109475972 134271072 -1610612608</internalNodes>
          <leafValues>
            3.555313349e-01 -7.479995489e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.077532887e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 7 1005861885 684789781 1370596546 41943392 -54678533 277512360 75497472 0</internalNodes>
          <leafValues>
            8.572857380e-01 -7.481518984e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 8 49387 0 459 1048576 134250731 -938999800 134270559 134217733</internalNodes>
          <leafValues>
            6.827892661e-01 -7.182390690e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 1343574033 -787230575 1359040513 -1895575551 -1073544959 -117391360 -2147426304 536891393</internalNodes>
          <leafValues>
            5.586376786e-01 -5.724312663e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-8.486984968e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 10 0 50331648 65793 184549376 257 1124073472 16777217 520093696</internalNodes>
          <leafValues>
            8.048780560e-01 -7.264248729e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 11 115 33554432 134217893 33554452 -2013263621 134217856 134217757 0</internalNodes>
          <leafValues>
            6.908575892e-01 -6.080159545e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 930168185 1007959441 -243066112 749764608 926483217 1610645521 102764560 -2076172272</internalNodes>
          <leafValues>
            4.256775677e-01 -8.071498275e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 327685 205825 65539 549683203 2097155 302989331 983363 89604091</internalNodes>
          <leafValues>
            7.865655422e-01 -3.980358243e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 14 1078850303 1426313539 -2147269179 18579459 163760895 1266912778 1208208943 675791487</internalNodes>
          <leafValues>
            4.840656519e-01 -7.265007496e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.578051448e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 15 251150335 247990452 545333248 8390721 163592516 541065216 0 4</internalNodes>
          <leafValues>
            8.188810945e-01 -6.735609174e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 1048881 1058083073 1360072721 655364368 144 -1476395008 2048 0</internalNodes>
          <leafValues>
            6.684625149e-01 -6.623806357e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 285282561 1392578817 1090605312 1158758401 0 -335544192 8224 134217729</internalNodes>
          <leafValues>
            5.452649593e-01 -5.673537254e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 536891880 -2143268783 -1069514687 536920097 180484 1413513216 1241595969 -414132141</internalNodes>
          <leafValues>
            4.493720233e-01 -7.810108066e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 33567097 -1891303119 -1856998413 1315995859 4842 -452770674 679747703 1409636603</internalNodes>
          <leafValues>
            6.797814369e-01 -3.985698819e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 0 0 5 133 134742152 134742024 8912905 -1886912376</internalNodes>
          <leafValues>
            2.744416893e-01 -9.085409045e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-6.883946657e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 21 490224637 -2817870 -2109177600 571490320 1627394106 1056768 1342718032 524288</internalNodes>
          <leafValues>
            7.690776587e-01 -6.949416399e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 4353 1359040528 1342263305 486609153 32 -134217728 134217728 16777216</internalNodes>
          <leafValues>
            5.183097124e-01 -8.380287886e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 -37095049 -956051327 1963425795 1158893843 -1071406974 -895760383 -805221365 1280833151</internalNodes>
          <leafValues>
            4.893462658e-01 -6.051514149e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 24 1284640771 11012304 1082130819 4229137 2311495 1929773123 1241736039 -276824065</internalNodes>
          <leafValues>
            3.552294970e-01 -8.580314517e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.354299188e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 25 262144 327680 0 589825 524296 134873096 524296 134744072</internalNodes>
          <leafValues>
            7.374875546e-01 -6.760858297e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 4096 -47906816 16777665 -280952768 0 -16744448 536877056 -50331640</internalNodes>
          <leafValues>
            4.055213928e-01 -8.950164318e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 19 34681979 -1891303245 -1873726733 706855123 70231 1309131918 1745100919 2002063867</internalNodes>
          <leafValues>
            7.057104707e-01 -4.920586646e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 4293 16 16896455 64 2283 939526272 134776922 64</internalNodes>
          <leafValues>
            5.187375546e-01 -5.916761160e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.392784357e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 28 930690933 107485441 1795178496 542130192 587741184 34082816 543162368 67108864</internalNodes>
          <leafValues>
            7.062750459e-01 -6.467206478e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 65 1048592 49607 1048580 8407243 8388608 134236175 4</internalNodes>
          <leafValues>
            5.068870783e-01 -6.802611947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 30 1426314051 -682504165 1426311499 -830222073 604217483 1485520897 -1064605693 1141633035</internalNodes>
          <leafValues>
            4.740650952e-01 -6.492885351e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 524327 1048582 196611 6291459 19 109182983 1075250275 4206143</internalNodes>
          <leafValues>
            7.479080558e-01 -4.164951146e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 5359087 1564722435 1108071623 575848515 1082386627 -401997821 139184743 50331714</internalNodes>
          <leafValues>
            5.001974106e-01 -5.590898395e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 -336273686 1682829331 -1071543424 -1967075743 -918073310 1153752067 -788241402 -873465017</internalNodes>
          <leafValues>
            4.357173145e-01 -7.724100351e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>4</maxWeakCount>
      <stageThreshold>-1.210370541e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 34 67132740 67392516 16384 0 67132480 -1400862720 0 0</internalNodes>
          <leafValues>
            6.756418347e-01 -6.954118013e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 35 18926075 33554432 33603822 17 -1979660037 -2004058112 4257151 134223989</internalNodes>
          <leafValues>
            6.209837794e-01 -4.474246502e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 17829905 319820049 286327041 16797968 16777224 1325402112 0 234881024</internalNodes>
          <leafValues>
            5.600983500e-01 -4.894652069e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 228079487 -1101555809 -593899537 -287845945 1152233407 -5042438 1778117631 768380532</internalNodes>
          <leafValues>
            4.219311178e-01 -5.439123511e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 9 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.001706362e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 38 17 33554432 16777233 16 16 134217728 526356 469764117</internalNodes>
          <leafValues>
            6.172097325e-01 -6.340659261e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1435587925 1427194641 1360351617 1225872727 524288 -603979776 1073741861 135334065</internalNodes>
          <leafValues>
            5.868197083e-01 -4.613408744e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 702570495 1713438785 -125507097 -481918779 671410911 -1473683317 613406847 538527819</internalNodes>
          <leafValues>
            4.801964462e-01 -5.422843695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 41 0 570425344 1 167772162 2 50331649 50463239 33554528</internalNodes>
          <leafValues>
            8.531580567e-01 -3.225551546e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 42 353467729 359862289 1397871375 232019740 134866457 857770112 -767455111 134217856</internalNodes>
          <leafValues>
            5.984443426e-01 -4.320329726e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 43 606246 102400 -1878982655 34312451 285819152 1678022731 -536246271 -738328971</internalNodes>
          <leafValues>
            3.680921793e-01 -7.655571103e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 10 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.843004704e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 44 4223281 1175523601 828526651 134231091 294291478 294127656 135271287 387816379</internalNodes>
          <leafValues>
            6.501837969e-01 -6.030914783e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 45 119275 837009411 -1073491761 -813449209 -938753809 1443348523 1073981807 1073940483</internalNodes>
          <leafValues>
            3.835813701e-01 -7.279260755e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 46 21 420478976 15 0 -1953986327 545292288 142608476 134250496</internalNodes>
          <leafValues>
            5.408159494e-01 -4.839524031e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 47 285298769 285282561 268521729 17912065 34 -1862270976 8192 68157440</internalNodes>
          <leafValues>
            4.059565663e-01 -5.572667122e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 48 829753663 -2015631523 1372682735 -273294397 -657908833 2122054092 757718139 2121327452</internalNodes>
          <leafValues>
            5.484986305e-01 -4.078269601e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 49 285232161 637976580 1141802185 546832912 688751 2005043969 445057871 577531671</internalNodes>
          <leafValues>
            7.215177417e-01 -3.162163496e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rect>
        7 0 2 2</rect></_>
    <_>
      <rect>
        0 1 6 4</rect></_>
    <_>
      <rect>
        14 5 1 7</rect></_>
    <_>
      <rect>
        4 0 3 2</rect></_>
    <_>
      <rect>
        1 4 1 7</rect></_>
    <_>
      <rect>
        4 1 2 2</rect></_>
    <_>
      <rect>
        6 6 3 10</rect></_>
    <_>
      <rect>
        4 5 3 6</rect></_>
    <_>
      <rect>
        0 27 2 3</rect></_>
    <_>
      <rect>
        14 21 1 5</rect></_>
    <_>
      <rect>
        6 1 4 2</rect></_>
    <_>
      <rect>
        0 5 2 3</rect></_>
    <_>
      <rect>
        5 4 2 10</rect></_>
    <_>
      <rect>
        6 1 2 2</rect></_>
    <_>
      <rect>
        0 29 1 2</rect></_>
    <_>
      <rect>
        7 5 2 5</rect></_>
    <_>
      <rect>
        12 3 2 5</rect></_>
    <_>
      <rect>
        12 27 2 3</rect></_>
    <_>
      <rect>
        5 4 3 2</rect></_>
    <_>
      <rect>
        5 0 3 1</rect></_>
    <_>
      <rect>
        0 0 4 2</rect></_>
    <_>
      <rect>
        5 6 3 3</rect></_>
    <_>
      <rect>
        12 2 2 11</rect></_>
    <_>
      <rect>
        15 30 1 2</rect></_>
    <_>
      <rect>
        8 3 2 2</rect></_>
    <_>
      <rect>
        1 1 3 2</rect></_>
    <_>
      <rect>
        6 30 4 2</rect></_>
    <_>
      <rect>
        0 20 2 5</rect></_>
    <_>
      <rect>
        5 4 2 5</rect></_>
    <_>
      <rect>
        0 5 2 10</rect></_>
    <_>
      <rect>
        15 24 1 4</rect></_>
    <_>
      <rect>
        7 1 2 2</rect></_>
    <_>
      <rect>
        0 23 1 4</rect></_>
    <_>
      <rect>
        6 6 2 1</rect></_>
    <_>
      <rect>
        0 3 6 11</rect></_>
    <_>
      <rect>
        0 33 2 1</rect></_>
    <_>
      <rect>
        12 3 2 1</rect></_>
    <_>
      <rect>
        0 2 1 5</rect></_>
    <_>
      <rect>
        0 0 6 2</rect></_>
    <_>
      <rect>
        12 33 2 1</rect></_>
    <_>
      <rect>
        1 31 1 1</rect></_>
    <_>
      <rect>
        7 2 3 2</rect></_>
    <_>
      <rect>
        14 7 1 7</rect></_>
    <_>
      <rect>
        4 3 2 2</rect></_>
    <_>
      <rect>
        4 0 3 1</rect></_>
    <_>
      <rect>
        0 15 1 7</rect></_>
    <_>
      <rect>
        1 6 2 2</rect></_>
    <_>
      <rect>
        12 26 2 3</rect></_>
    <_>
      <rect>
        0 18 1 2</rect></_>
    <_>
      <rect>
        8 3 2 1</rect></_>
  </features>
</cascade>
</opencv_storage>
