<?xml version="1.0"?>
<!-- MB-LBP cascade written by richmap train-detector; loads in OpenCV's cv::CascadeClassifier. -->
<opencv_storage>
<cascade>
  <stageType>BOOST</stageType>
  <featureType>LBP</featureType>
  <height>36</height>
  <width>12</width>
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
  <stageNum>9</stageNum>
  <stages>
    <!-- stage 0 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-1.032667518e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 0 2098780637 201347072 0 0 -124200296 -2004336504 -1744824312 134217856</internalNodes>
          <leafValues>
            9.208946824e-01 -8.275787234e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 1 260624076 -74940280 0 226525320 134217736 -1207943032 0 419430536</internalNodes>
          <leafValues>
            8.219886422e-01 -7.355534434e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 2 1118481 421462273 151195905 219090951 34078722 -1113915254 1073741826 134742016</internalNodes>
          <leafValues>
            8.207883835e-01 -5.326799750e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 3 1073795152 -1073627136 0 -1006157824 -1073692669 -939360256 49154 -900734906</internalNodes>
          <leafValues>
            4.559230208e-01 -8.332613111e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 4 1494483455 1935835989 1376094427 1067198 -519591693 1166033365 -1937602057 189178</internalNodes>
          <leafValues>
            6.072216034e-01 -5.781288147e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 1 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-8.371177912e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 5 1056968704 218103808 8 0 -7829364 -1191182336 939526156 268435456</internalNodes>
          <leafValues>
            8.342739940e-01 -8.454128504e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 6 168298696 -552021880 352323841 251691136 134217728 142606400 0 339787904</internalNodes>
          <leafValues>
            8.047140241e-01 -6.518842578e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 7 115455 -585916158 1073824867 -1010352111 9633967 -1081933815 134371199 1329840327</internalNodes>
          <leafValues>
            6.601793170e-01 -7.510645986e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 2 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-9.153351188e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 8 1024465156 520617992 17301504 201326592 -1148679000 -1451227136 134219784 16777224</internalNodes>
          <leafValues>
            8.175438643e-01 -7.639011741e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 9 193 2030108672 1073972327 1325465600 1107298555 -1098186750 168431114 167772160</internalNodes>
          <leafValues>
            7.188308835e-01 -7.229664922e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 10 2200 -1181745016 256 -1929379840 8 -2004842360 134217728 2176</internalNodes>
          <leafValues>
            5.715325475e-01 -6.865169406e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 3 -->
    <_>
      <maxWeakCount>3</maxWeakCount>
      <stageThreshold>-7.692053914e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 11 1878851071 804047278 1073750080 2097216 79718434 17305864 4214784 67162112</internalNodes>
          <leafValues>
            8.400927186e-01 -7.005257607e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 12 1359040769 1362301205 291717379 1329025347 -805255029 -334823294 1611393603 1225520139</internalNodes>
          <leafValues>
            6.359718442e-01 -7.491772175e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 13 1560285184 620756992 2 0 -1199535990 -2013265920 134219816 0</internalNodes>
          <leafValues>
            6.804975867e-01 -6.551496387e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 4 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-9.217657447e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 14 749739007 781467837 130059524 178290752 1526749984 150774144 67109952 67116132</internalNodes>
          <leafValues>
            7.962373495e-01 -6.748726368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 15 1052693 215746901 16 134218000 789066036 -612368231 167788560 -1110672420</internalNodes>
          <leafValues>
            5.364651084e-01 -7.762095332e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 16 160481480 -587198192 -2130669563 17830016 142606472 -1945599992 49160 205588688</internalNodes>
          <leafValues>
            6.726779342e-01 -5.505298376e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 1162475759 1790918658 -2145140505 -877274105 -1073585681 -1165000575 142824831 1661468663</internalNodes>
          <leafValues>
            5.191694498e-01 -6.869259477e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 18 528488517 135331921 134250751 4 -1149232657 16777224 160039164 352327680</internalNodes>
          <leafValues>
            5.606768131e-01 -6.693739891e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 5 -->
    <_>
      <maxWeakCount>5</maxWeakCount>
      <stageThreshold>-9.424049854e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 19 215269614 -1350008640 0 50380928 0 8953856 0 49152</internalNodes>
          <leafValues>
            7.582478523e-01 -6.995575428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 20 520094720 2139619584 0 218103808 -1148712828 -1174402944 134219784 134219776</internalNodes>
          <leafValues>
            5.734140277e-01 -6.692104936e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 21 1465242489 1931428099 403787776 1295244615 -2143090102 -334790517 1610807619 1534844207</internalNodes>
          <leafValues>
            6.201500893e-01 -5.567235947e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 22 269488335 1258373392 1426645227 722944003 1229130863 -91520893 135217279 173031520</internalNodes>
          <leafValues>
            5.305122137e-01 -5.636033416e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 23 1006335861 1343263773 -2063592160 1073758225 -245883888 1879048209 1493172240 -579469955</internalNodes>
          <leafValues>
            4.525744319e-01 -7.553681135e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 6 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-8.948069811e-01</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 24 243796136 -7829368 4 218103808 168296584 -662175576 101187594 0</internalNodes>
          <leafValues>
            5.692943931e-01 -7.747531533e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 25 2133949184 10502144 -1593835520 0 -81262591 67108866 1082132488 1343282440</internalNodes>
          <leafValues>
            6.164799929e-01 -5.808068514e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 26 1362694925 319112513 1897070755 119215443 1229062247 -1098145653 -435248829 1282402763</internalNodes>
          <leafValues>
            5.919876695e-01 -5.437514782e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 27 0 1174470656 0 201392128 202 -74841982 8 -1979711488</internalNodes>
          <leafValues>
            3.932424486e-01 -7.131136060e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 28 1073791042 -872366080 98304 17022976 1073922048 -536838142 65536 -682630370</internalNodes>
          <leafValues>
            2.556612790e-01 -8.181762695e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 29 268435457 352915713 1342247169 587796497 -2139060086 -607518582 170428938 134221832</internalNodes>
          <leafValues>
            3.556007445e-01 -6.270257235e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 7 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.386031866e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 30 217333759 1861165259 1207959776 167772176 246225441 605061120 571490321 4206644</internalNodes>
          <leafValues>
            5.545047522e-01 -6.554622054e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 31 8195 -587087872 16842763 1291911168 167837839 -1148483445 737627 1258553344</internalNodes>
          <leafValues>
            5.147355795e-01 -5.864602923e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 32 151520256 -654278656 49409 1291882496 16793668 -1668808704 1207959552 11879618</internalNodes>
          <leafValues>
            6.125468016e-01 -4.537692368e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 33 67309937 1323041053 150999317 -1600651048 -1417004235 -310378456 813699408 -2143287288</internalNodes>
          <leafValues>
            3.515608609e-01 -6.852828264e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 17 16841167 1788706835 -2145319840 168119298 1753475467 -402292733 1208573271 1510042483</internalNodes>
          <leafValues>
            4.739874303e-01 -4.872078300e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 34 4161 -2147237888 0 4407296 -2147434494 -939360256 -2147336190 -355491550</internalNodes>
          <leafValues>
            2.721836269e-01 -8.851007819e-01</leafValues></_>
      </weakClassifiers></_>
    <!-- stage 8 -->
    <_>
      <maxWeakCount>6</maxWeakCount>
      <stageThreshold>-1.162214160e+00</stageThreshold>
      <weakClassifiers>
        <_>
          <internalNodes>
            0 -1 35 1968504693 1428184337 -783188447 7381401 -862664376 -994015212 12582912 67118598</internalNodes>
          <leafValues>
            5.768765807e-01 -5.179328322e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 36 1048576 319885312 0 151126016 134776978 -1148485504 -2013231102 -2012741632</internalNodes>
          <leafValues>
            3.212614954e-01 -8.155148625e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 37 21030654 1133621649 1342190059 -895237886 774676719 -377288694 159793535 1594068075</internalNodes>
          <leafValues>
            5.217305422e-01 -4.705442488e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 38 1058078720 -1929379840 134217728 67108864 -1078919040 1998585856 -1744828408 1484785800</internalNodes>
          <leafValues>
            4.174578786e-01 -6.108350158e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 39 1074795780 537919773 131108 -2112880637 -1986558862 571508872 8980554 302385294</internalNodes>
          <leafValues>
            6.547915339e-01 -3.588333428e-01</leafValues></_>
        <_>
          <internalNodes>
            0 -1 40 1896894804 -1945075712 0 0 -2012706752 98312 134234112 1074905102</internalNodes>
          <leafValues>
            5.831532478e-01 -3.281057179e-01</leafValues></_>
      </weakClassifiers></_>
  </stages>
  <features>
    <_>
      <rect>
        0 2 3 3</rect></_>
    <_>
      <rect>
        5 2 2 4</rect></_>
    <_>
      <rect>
        8 18 1 6</rect></_>
    <_>
      <rect>
        2 0 3 2</rect></_>
    <_>
      <rect>
        0 0 1 2</rect></_>
    <_>
      <rect>
        0 2 2 4</rect></_>
    <_>
      <rect>
        6 2 2 3</rect></_>
    <_>
      <rect>
        0 30 1 2</rect></_>
    <_>
      <rect>
        3 2 1 6</rect></_>
    <_>
      <rect>
        1 21 1 5</rect></_>
    <_>
      <rect>
        6 1 2 10</rect></_>
    <_>
      <rect>
        5 2 1 3</rect></_>
    <_>
      <rect>
        9 30 1 2</rect></_>
    <_>
      <rect>
        0 3 2 2</rect></_>
    <_>
      <rect>
        5 2 1 10</rect></_>
    <_>
      <rect>
        3 0 2 12</rect></_>
    <_>
      <rect>
        6 4 2 1</rect></_>
    <_>
      <rect>
        0 33 1 1</rect></_>
    <_>
      <rect>
        1 1 1 5</rect></_>
    <_>
      <rect>
        6 2 1 3</rect></_>
    <_>
      <rect>
        2 4 1 7</rect></_>
    <_>
      <rect>
        9 33 1 1</rect></_>
    <_>
      <rect>
        0 26 1 3</rect></_>
    <_>
      <rect>
        4 0 1 12</rect></_>
    <_>
      <rect>
        7 3 1 4</rect></_>
    <_>
      <rect>
        3 1 1 4</rect></_>
    <_>
      <rect>
        9 32 1 1</rect></_>
    <_>
      <rect>
        0 18 2 6</rect></_>
    <_>
      <rect>
        4 0 2 2</rect></_>
    <_>
      <rect>
        8 27 1 3</rect></_>
    <_>
      <rect>
        5 2 1 7</rect></_>
    <_>
      <rect>
        1 27 1 3</rect></_>
    <_>
      <rect>
        6 3 2 1</rect></_>
    <_>
      <rect>
        3 5 2 10</rect></_>
    <_>
      <rect>
        0 0 4 2</rect></_>
    <_>
      <rect>
        4 4 1 1</rect></_>
    <_>
      <rect>
        6 15 2 7</rect></_>
    <_>
      <rect>
        0 32 1 1</rect></_>
    <_>
      <rect>
        1 0 2 12</rect></_>
    <_>
      <rect>
        0 0 2 1</rect></_>
    <_>
      <rect>
        2 1 2 2</rect></_>
  </features>
</cascade>
</opencv_storage>
