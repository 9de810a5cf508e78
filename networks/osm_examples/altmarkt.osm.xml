<?xml version="1.0" encoding="UTF-8"?>
<!-- Altmarkt: a made-up market town for trying `pml-sumo import-osm` (not real OSM data).
     A street grid with one-way streets, a four-lane ring road with rounded corners, a
     roundabout, and a country road with an S-bend to a hamlet loop. -->
<osm version="0.6" generator="pml_sumo hand-made example">
  <bounds minlat="47.9896705" minlon="10.2249812" maxlat="47.9963255" maxlon="10.2528427"/>
  <node id="20000" version="1" lat="47.9896705" lon="10.2317000"/>
  <node id="20001" version="1" lat="47.9903000" lon="10.2317000"/>
  <node id="20002" version="1" lat="47.9911094" lon="10.2317000"/>
  <node id="20003" version="1" lat="47.9919188" lon="10.2317000"/>
  <node id="20004" version="1" lat="47.9927282" lon="10.2317000"/>
  <node id="20005" version="1" lat="47.9935376" lon="10.2317000"/>
  <node id="20006" version="1" lat="47.9943469" lon="10.2317000"/>
  <node id="20007" version="1" lat="47.9949765" lon="10.2317000"/>
  <node id="20008" version="1" lat="47.9896705" lon="10.2331781"/>
  <node id="20009" version="1" lat="47.9903000" lon="10.2331781"/>
  <node id="20010" version="1" lat="47.9911094" lon="10.2331781"/>
  <node id="20011" version="1" lat="47.9919188" lon="10.2331781"/>
  <node id="20012" version="1" lat="47.9927282" lon="10.2331781"/>
  <node id="20013" version="1" lat="47.9935376" lon="10.2331781"/>
  <node id="20014" version="1" lat="47.9943469" lon="10.2331781"/>
  <node id="20015" version="1" lat="47.9949765" lon="10.2331781"/>
  <node id="20016" version="1" lat="47.9896705" lon="10.2346563"/>
  <node id="20017" version="1" lat="47.9903000" lon="10.2346563"/>
  <node id="20018" version="1" lat="47.9911094" lon="10.2346563"/>
  <node id="20019" version="1" lat="47.9919188" lon="10.2346563"/>
  <node id="20020" version="1" lat="47.9927282" lon="10.2346563"/>
  <node id="20021" version="1" lat="47.9935376" lon="10.2346563"/>
  <node id="20022" version="1" lat="47.9943469" lon="10.2346563"/>
  <node id="20023" version="1" lat="47.9949765" lon="10.2346563"/>
  <node id="20024" version="1" lat="47.9949765" lon="10.2361344"/>
  <node id="20025" version="1" lat="47.9943469" lon="10.2361344"/>
  <node id="20026" version="1" lat="47.9935376" lon="10.2361344"/>
  <node id="20027" version="1" lat="47.9927282" lon="10.2361344"/>
  <node id="20028" version="1" lat="47.9919188" lon="10.2361344"/>
  <node id="20029" version="1" lat="47.9911094" lon="10.2361344"/>
  <node id="20030" version="1" lat="47.9903000" lon="10.2361344"/>
  <node id="20031" version="1" lat="47.9896705" lon="10.2361344"/>
  <node id="20032" version="1" lat="47.9896705" lon="10.2376126"/>
  <node id="20033" version="1" lat="47.9903000" lon="10.2376126"/>
  <node id="20034" version="1" lat="47.9911094" lon="10.2376126"/>
  <node id="20035" version="1" lat="47.9919188" lon="10.2376126"/>
  <node id="20036" version="1" lat="47.9927282" lon="10.2376126"/>
  <node id="20037" version="1" lat="47.9935376" lon="10.2376126"/>
  <node id="20038" version="1" lat="47.9943469" lon="10.2376126"/>
  <node id="20039" version="1" lat="47.9949765" lon="10.2376126"/>
  <node id="20040" version="1" lat="47.9896705" lon="10.2390907"/>
  <node id="20041" version="1" lat="47.9903000" lon="10.2390907"/>
  <node id="20042" version="1" lat="47.9911094" lon="10.2390907"/>
  <node id="20043" version="1" lat="47.9919188" lon="10.2390907"/>
  <node id="20044" version="1" lat="47.9927282" lon="10.2390907"/>
  <node id="20045" version="1" lat="47.9935376" lon="10.2390907"/>
  <node id="20046" version="1" lat="47.9943469" lon="10.2390907"/>
  <node id="20047" version="1" lat="47.9949765" lon="10.2390907"/>
  <node id="20048" version="1" lat="47.9896705" lon="10.2405688"/>
  <node id="20049" version="1" lat="47.9903000" lon="10.2405688"/>
  <node id="20050" version="1" lat="47.9911094" lon="10.2405688"/>
  <node id="20051" version="1" lat="47.9919188" lon="10.2405688"/>
  <node id="20052" version="1" lat="47.9927282" lon="10.2405688"/>
  <node id="20053" version="1" lat="47.9935376" lon="10.2405688"/>
  <node id="20054" version="1" lat="47.9943469" lon="10.2405688"/>
  <node id="20055" version="1" lat="47.9949765" lon="10.2405688"/>
  <node id="20056" version="1" lat="47.9903000" lon="10.2307594"/>
  <node id="20057" version="1" lat="47.9903000" lon="10.2415095"/>
  <node id="20058" version="1" lat="47.9911094" lon="10.2307594"/>
  <node id="20059" version="1" lat="47.9911094" lon="10.2415095"/>
  <node id="20060" version="1" lat="47.9919188" lon="10.2307594"/>
  <node id="20061" version="1" lat="47.9919188" lon="10.2415095"/>
  <node id="20062" version="1" lat="47.9927282" lon="10.2307594"/>
  <node id="20063" version="1" lat="47.9927282" lon="10.2415095"/>
  <node id="20064" version="1" lat="47.9935376" lon="10.2415095"/>
  <node id="20065" version="1" lat="47.9935376" lon="10.2307594"/>
  <node id="20066" version="1" lat="47.9943469" lon="10.2307594"/>
  <node id="20067" version="1" lat="47.9943469" lon="10.2415095"/>
  <node id="20068" version="1" lat="47.9896705" lon="10.2314312"/>
  <node id="20069" version="1" lat="47.9896705" lon="10.2408376"/>
  <node id="20070" version="1" lat="47.9896777" lon="10.2409545"/>
  <node id="20071" version="1" lat="47.9896975" lon="10.2410674"/>
  <node id="20072" version="1" lat="47.9897307" lon="10.2411735"/>
  <node id="20073" version="1" lat="47.9897757" lon="10.2412689"/>
  <node id="20074" version="1" lat="47.9898315" lon="10.2413522"/>
  <node id="20075" version="1" lat="47.9898953" lon="10.2414194"/>
  <node id="20076" version="1" lat="47.9899664" lon="10.2414691"/>
  <node id="20077" version="1" lat="47.9900419" lon="10.2414987"/>
  <node id="20078" version="1" lat="47.9901201" lon="10.2415095"/>
  <node id="20079" version="1" lat="47.9945268" lon="10.2415095"/>
  <node id="20080" version="1" lat="47.9946050" lon="10.2414987"/>
  <node id="20081" version="1" lat="47.9946806" lon="10.2414691"/>
  <node id="20082" version="1" lat="47.9947516" lon="10.2414194"/>
  <node id="20083" version="1" lat="47.9948155" lon="10.2413522"/>
  <node id="20084" version="1" lat="47.9948712" lon="10.2412689"/>
  <node id="20085" version="1" lat="47.9949162" lon="10.2411735"/>
  <node id="20086" version="1" lat="47.9949495" lon="10.2410674"/>
  <node id="20087" version="1" lat="47.9949693" lon="10.2409545"/>
  <node id="20088" version="1" lat="47.9949765" lon="10.2408376"/>
  <node id="20089" version="1" lat="47.9949765" lon="10.2314312"/>
  <node id="20090" version="1" lat="47.9949693" lon="10.2313143"/>
  <node id="20091" version="1" lat="47.9949495" lon="10.2312015"/>
  <node id="20092" version="1" lat="47.9949162" lon="10.2310953"/>
  <node id="20093" version="1" lat="47.9948712" lon="10.2309999"/>
  <node id="20094" version="1" lat="47.9948155" lon="10.2309166"/>
  <node id="20095" version="1" lat="47.9947516" lon="10.2308494"/>
  <node id="20096" version="1" lat="47.9946806" lon="10.2307997"/>
  <node id="20097" version="1" lat="47.9946050" lon="10.2307701"/>
  <node id="20098" version="1" lat="47.9945268" lon="10.2307594"/>
  <node id="20099" version="1" lat="47.9901201" lon="10.2307594"/>
  <node id="20100" version="1" lat="47.9900419" lon="10.2307701"/>
  <node id="20101" version="1" lat="47.9899664" lon="10.2307997"/>
  <node id="20102" version="1" lat="47.9898953" lon="10.2308494"/>
  <node id="20103" version="1" lat="47.9898315" lon="10.2309166"/>
  <node id="20104" version="1" lat="47.9897757" lon="10.2309999"/>
  <node id="20105" version="1" lat="47.9897307" lon="10.2310953"/>
  <node id="20106" version="1" lat="47.9896975" lon="10.2312015"/>
  <node id="20107" version="1" lat="47.9896777" lon="10.2313143"/>
  <node id="20108" version="1" lat="47.9927282" lon="10.2441970"/>
  <node id="20109" version="1" lat="47.9927381" lon="10.2443717"/>
  <node id="20110" version="1" lat="47.9927659" lon="10.2445423"/>
  <node id="20111" version="1" lat="47.9928127" lon="10.2447036"/>
  <node id="20112" version="1" lat="47.9928766" lon="10.2448514"/>
  <node id="20113" version="1" lat="47.9929557" lon="10.2449817"/>
  <node id="20114" version="1" lat="47.9930483" lon="10.2450906"/>
  <node id="20115" version="1" lat="47.9931508" lon="10.2451766"/>
  <node id="20116" version="1" lat="47.9932615" lon="10.2452357"/>
  <node id="20117" version="1" lat="47.9945646" lon="10.2457571"/>
  <node id="20118" version="1" lat="47.9946752" lon="10.2458162"/>
  <node id="20119" version="1" lat="47.9947777" lon="10.2459022"/>
  <node id="20120" version="1" lat="47.9948703" lon="10.2460111"/>
  <node id="20121" version="1" lat="47.9949486" lon="10.2461414"/>
  <node id="20122" version="1" lat="47.9950124" lon="10.2462892"/>
  <node id="20123" version="1" lat="47.9950592" lon="10.2464505"/>
  <node id="20124" version="1" lat="47.9950880" lon="10.2466198"/>
  <node id="20125" version="1" lat="47.9950979" lon="10.2467958"/>
  <node id="20126" version="1" lat="47.9950979" lon="10.2508271"/>
  <node id="20127" version="1" lat="47.9953227" lon="10.2508271"/>
  <node id="20128" version="1" lat="47.9953614" lon="10.2508325"/>
  <node id="20129" version="1" lat="47.9953992" lon="10.2508473"/>
  <node id="20130" version="1" lat="47.9954351" lon="10.2508714"/>
  <node id="20131" version="1" lat="47.9954666" lon="10.2509050"/>
  <node id="20132" version="1" lat="47.9954945" lon="10.2509467"/>
  <node id="20133" version="1" lat="47.9955170" lon="10.2509951"/>
  <node id="20134" version="1" lat="47.9955340" lon="10.2510475"/>
  <node id="20135" version="1" lat="47.9955439" lon="10.2511039"/>
  <node id="20136" version="1" lat="47.9955475" lon="10.2511630"/>
  <node id="20137" version="1" lat="47.9955475" lon="10.2525068"/>
  <node id="20138" version="1" lat="47.9955439" lon="10.2525646"/>
  <node id="20139" version="1" lat="47.9955340" lon="10.2526210"/>
  <node id="20140" version="1" lat="47.9955170" lon="10.2526748"/>
  <node id="20141" version="1" lat="47.9954945" lon="10.2527218"/>
  <node id="20142" version="1" lat="47.9954666" lon="10.2527635"/>
  <node id="20143" version="1" lat="47.9954351" lon="10.2527971"/>
  <node id="20144" version="1" lat="47.9953992" lon="10.2528226"/>
  <node id="20145" version="1" lat="47.9953614" lon="10.2528374"/>
  <node id="20146" version="1" lat="47.9953227" lon="10.2528427"/>
  <node id="20147" version="1" lat="47.9948730" lon="10.2528427"/>
  <node id="20148" version="1" lat="47.9948335" lon="10.2528374"/>
  <node id="20149" version="1" lat="47.9947957" lon="10.2528226"/>
  <node id="20150" version="1" lat="47.9947606" lon="10.2527971"/>
  <node id="20151" version="1" lat="47.9947283" lon="10.2527635"/>
  <node id="20152" version="1" lat="47.9947004" lon="10.2527218"/>
  <node id="20153" version="1" lat="47.9946779" lon="10.2526748"/>
  <node id="20154" version="1" lat="47.9946617" lon="10.2526210"/>
  <node id="20155" version="1" lat="47.9946518" lon="10.2525646"/>
  <node id="20156" version="1" lat="47.9946482" lon="10.2525068"/>
  <node id="20157" version="1" lat="47.9946482" lon="10.2511630"/>
  <node id="20158" version="1" lat="47.9946518" lon="10.2511039"/>
  <node id="20159" version="1" lat="47.9946617" lon="10.2510475"/>
  <node id="20160" version="1" lat="47.9946779" lon="10.2509951"/>
  <node id="20161" version="1" lat="47.9947004" lon="10.2509467"/>
  <node id="20162" version="1" lat="47.9947283" lon="10.2509050"/>
  <node id="20163" version="1" lat="47.9947606" lon="10.2508714"/>
  <node id="20164" version="1" lat="47.9947957" lon="10.2508473"/>
  <node id="20165" version="1" lat="47.9948335" lon="10.2508325"/>
  <node id="20166" version="1" lat="47.9948730" lon="10.2508271"/>
  <node id="20167" version="1" lat="47.9927282" lon="10.2301950"/>
  <node id="20168" version="1" lat="47.9928091" lon="10.2301627"/>
  <node id="20169" version="1" lat="47.9928685" lon="10.2300740"/>
  <node id="20170" version="1" lat="47.9928900" lon="10.2299531"/>
  <node id="20171" version="1" lat="47.9928685" lon="10.2298322"/>
  <node id="20172" version="1" lat="47.9928091" lon="10.2297435"/>
  <node id="20173" version="1" lat="47.9927282" lon="10.2297112"/>
  <node id="20174" version="1" lat="47.9926472" lon="10.2297435"/>
  <node id="20175" version="1" lat="47.9925879" lon="10.2298322"/>
  <node id="20176" version="1" lat="47.9925663" lon="10.2299531"/>
  <node id="20177" version="1" lat="47.9925879" lon="10.2300740"/>
  <node id="20178" version="1" lat="47.9926472" lon="10.2301627"/>
  <node id="20179" version="1" lat="47.9927282" lon="10.2265937"/>
  <node id="20180" version="1" lat="47.9927444" lon="10.2263142"/>
  <node id="20181" version="1" lat="47.9927929" lon="10.2260428"/>
  <node id="20182" version="1" lat="47.9928730" lon="10.2257874"/>
  <node id="20183" version="1" lat="47.9929809" lon="10.2255577"/>
  <node id="20184" version="1" lat="47.9931140" lon="10.2253588"/>
  <node id="20185" version="1" lat="47.9932678" lon="10.2251975"/>
  <node id="20186" version="1" lat="47.9934386" lon="10.2250779"/>
  <node id="20187" version="1" lat="47.9936203" lon="10.2250054"/>
  <node id="20188" version="1" lat="47.9938074" lon="10.2249812"/>
  <node id="20189" version="1" lat="47.9963255" lon="10.2249812"/>
  <node id="20190" version="1" lat="47.9909295" lon="10.2299531"/>
  <node id="20191" version="1" lat="47.9913792" lon="10.2337156"/>
  <node id="20192" version="1" lat="47.9916490" lon="10.2357313"/>
  <node id="20193" version="1" lat="47.9914691" lon="10.2373438"/>
  <node id="20194" version="1" lat="47.9920986" lon="10.2384188"/>
  <node id="20195" version="1" lat="47.9923684" lon="10.2388219"/>
  <way id="3000" version="1">
    <nd ref="20000"/>
    <nd ref="20001"/>
    <nd ref="20002"/>
    <nd ref="20003"/>
    <nd ref="20004"/>
    <nd ref="20005"/>
    <nd ref="20006"/>
    <nd ref="20007"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Kornstraße"/>
  </way>
  <way id="3001" version="1">
    <nd ref="20008"/>
    <nd ref="20009"/>
    <nd ref="20010"/>
    <nd ref="20011"/>
    <nd ref="20012"/>
    <nd ref="20013"/>
    <nd ref="20014"/>
    <nd ref="20015"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="oneway" v="yes"/>
    <tag k="name" v="Gerbergasse"/>
  </way>
  <way id="3002" version="1">
    <nd ref="20016"/>
    <nd ref="20017"/>
    <nd ref="20018"/>
    <nd ref="20019"/>
    <nd ref="20020"/>
    <nd ref="20021"/>
    <nd ref="20022"/>
    <nd ref="20023"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Marktgasse"/>
  </way>
  <way id="3003" version="1">
    <nd ref="20024"/>
    <nd ref="20025"/>
    <nd ref="20026"/>
    <nd ref="20027"/>
    <nd ref="20028"/>
    <nd ref="20029"/>
    <nd ref="20030"/>
    <nd ref="20031"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="oneway" v="yes"/>
    <tag k="name" v="Schulstraße"/>
  </way>
  <way id="3004" version="1">
    <nd ref="20032"/>
    <nd ref="20033"/>
    <nd ref="20034"/>
    <nd ref="20035"/>
    <nd ref="20036"/>
    <nd ref="20037"/>
    <nd ref="20038"/>
    <nd ref="20039"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Mühlweg"/>
  </way>
  <way id="3005" version="1">
    <nd ref="20040"/>
    <nd ref="20041"/>
    <nd ref="20042"/>
    <nd ref="20043"/>
    <nd ref="20044"/>
    <nd ref="20045"/>
    <nd ref="20046"/>
    <nd ref="20047"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="oneway" v="yes"/>
    <tag k="name" v="Färbergasse"/>
  </way>
  <way id="3006" version="1">
    <nd ref="20048"/>
    <nd ref="20049"/>
    <nd ref="20050"/>
    <nd ref="20051"/>
    <nd ref="20052"/>
    <nd ref="20053"/>
    <nd ref="20054"/>
    <nd ref="20055"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Hafergasse"/>
  </way>
  <way id="3007" version="1">
    <nd ref="20056"/>
    <nd ref="20001"/>
    <nd ref="20009"/>
    <nd ref="20017"/>
    <nd ref="20030"/>
    <nd ref="20033"/>
    <nd ref="20041"/>
    <nd ref="20049"/>
    <nd ref="20057"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Untere Gasse"/>
  </way>
  <way id="3008" version="1">
    <nd ref="20058"/>
    <nd ref="20002"/>
    <nd ref="20010"/>
    <nd ref="20018"/>
    <nd ref="20029"/>
    <nd ref="20034"/>
    <nd ref="20042"/>
    <nd ref="20050"/>
    <nd ref="20059"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="oneway" v="yes"/>
    <tag k="name" v="Spitalgasse"/>
  </way>
  <way id="3009" version="1">
    <nd ref="20060"/>
    <nd ref="20003"/>
    <nd ref="20011"/>
    <nd ref="20019"/>
    <nd ref="20028"/>
    <nd ref="20035"/>
    <nd ref="20043"/>
    <nd ref="20051"/>
    <nd ref="20061"/>
    <tag k="highway" v="tertiary"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Marktplatz"/>
  </way>
  <way id="3010" version="1">
    <nd ref="20062"/>
    <nd ref="20004"/>
    <nd ref="20012"/>
    <nd ref="20020"/>
    <nd ref="20027"/>
    <nd ref="20036"/>
    <nd ref="20044"/>
    <nd ref="20052"/>
    <nd ref="20063"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Kirchgasse"/>
  </way>
  <way id="3011" version="1">
    <nd ref="20064"/>
    <nd ref="20053"/>
    <nd ref="20045"/>
    <nd ref="20037"/>
    <nd ref="20026"/>
    <nd ref="20021"/>
    <nd ref="20013"/>
    <nd ref="20005"/>
    <nd ref="20065"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="oneway" v="yes"/>
    <tag k="name" v="Obere Gasse"/>
  </way>
  <way id="3012" version="1">
    <nd ref="20066"/>
    <nd ref="20006"/>
    <nd ref="20014"/>
    <nd ref="20022"/>
    <nd ref="20025"/>
    <nd ref="20038"/>
    <nd ref="20046"/>
    <nd ref="20054"/>
    <nd ref="20067"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Burggasse"/>
  </way>
  <way id="3013" version="1">
    <nd ref="20068"/>
    <nd ref="20000"/>
    <nd ref="20008"/>
    <nd ref="20016"/>
    <nd ref="20031"/>
    <nd ref="20032"/>
    <nd ref="20040"/>
    <nd ref="20048"/>
    <nd ref="20069"/>
    <nd ref="20070"/>
    <nd ref="20071"/>
    <nd ref="20072"/>
    <nd ref="20073"/>
    <nd ref="20074"/>
    <nd ref="20075"/>
    <nd ref="20076"/>
    <nd ref="20077"/>
    <nd ref="20078"/>
    <nd ref="20057"/>
    <nd ref="20059"/>
    <nd ref="20061"/>
    <nd ref="20063"/>
    <nd ref="20064"/>
    <nd ref="20067"/>
    <nd ref="20079"/>
    <nd ref="20080"/>
    <nd ref="20081"/>
    <nd ref="20082"/>
    <nd ref="20083"/>
    <nd ref="20084"/>
    <nd ref="20085"/>
    <nd ref="20086"/>
    <nd ref="20087"/>
    <nd ref="20088"/>
    <nd ref="20055"/>
    <nd ref="20047"/>
    <nd ref="20039"/>
    <nd ref="20024"/>
    <nd ref="20023"/>
    <nd ref="20015"/>
    <nd ref="20007"/>
    <nd ref="20089"/>
    <nd ref="20090"/>
    <nd ref="20091"/>
    <nd ref="20092"/>
    <nd ref="20093"/>
    <nd ref="20094"/>
    <nd ref="20095"/>
    <nd ref="20096"/>
    <nd ref="20097"/>
    <nd ref="20098"/>
    <nd ref="20066"/>
    <nd ref="20065"/>
    <nd ref="20062"/>
    <nd ref="20060"/>
    <nd ref="20058"/>
    <nd ref="20056"/>
    <nd ref="20099"/>
    <nd ref="20100"/>
    <nd ref="20101"/>
    <nd ref="20102"/>
    <nd ref="20103"/>
    <nd ref="20104"/>
    <nd ref="20105"/>
    <nd ref="20106"/>
    <nd ref="20107"/>
    <nd ref="20068"/>
    <tag k="highway" v="secondary"/>
    <tag k="lanes" v="4"/>
    <tag k="maxspeed" v="50"/>
    <tag k="name" v="Ringstraße"/>
  </way>
  <way id="3014" version="1">
    <nd ref="20063"/>
    <nd ref="20108"/>
    <nd ref="20109"/>
    <nd ref="20110"/>
    <nd ref="20111"/>
    <nd ref="20112"/>
    <nd ref="20113"/>
    <nd ref="20114"/>
    <nd ref="20115"/>
    <nd ref="20116"/>
    <nd ref="20117"/>
    <nd ref="20118"/>
    <nd ref="20119"/>
    <nd ref="20120"/>
    <nd ref="20121"/>
    <nd ref="20122"/>
    <nd ref="20123"/>
    <nd ref="20124"/>
    <nd ref="20125"/>
    <nd ref="20126"/>
    <tag k="highway" v="tertiary"/>
    <tag k="maxspeed" v="70"/>
    <tag k="name" v="Talstraße"/>
  </way>
  <way id="3015" version="1">
    <nd ref="20126"/>
    <nd ref="20127"/>
    <nd ref="20128"/>
    <nd ref="20129"/>
    <nd ref="20130"/>
    <nd ref="20131"/>
    <nd ref="20132"/>
    <nd ref="20133"/>
    <nd ref="20134"/>
    <nd ref="20135"/>
    <nd ref="20136"/>
    <nd ref="20137"/>
    <nd ref="20138"/>
    <nd ref="20139"/>
    <nd ref="20140"/>
    <nd ref="20141"/>
    <nd ref="20142"/>
    <nd ref="20143"/>
    <nd ref="20144"/>
    <nd ref="20145"/>
    <nd ref="20146"/>
    <nd ref="20147"/>
    <nd ref="20148"/>
    <nd ref="20149"/>
    <nd ref="20150"/>
    <nd ref="20151"/>
    <nd ref="20152"/>
    <nd ref="20153"/>
    <nd ref="20154"/>
    <nd ref="20155"/>
    <nd ref="20156"/>
    <nd ref="20157"/>
    <nd ref="20158"/>
    <nd ref="20159"/>
    <nd ref="20160"/>
    <nd ref="20161"/>
    <nd ref="20162"/>
    <nd ref="20163"/>
    <nd ref="20164"/>
    <nd ref="20165"/>
    <nd ref="20166"/>
    <nd ref="20126"/>
    <tag k="highway" v="residential"/>
    <tag k="maxspeed" v="30"/>
    <tag k="name" v="Weilerweg"/>
  </way>
  <way id="3016" version="1">
    <nd ref="20167"/>
    <nd ref="20168"/>
    <nd ref="20169"/>
    <nd ref="20170"/>
    <nd ref="20171"/>
    <nd ref="20172"/>
    <nd ref="20173"/>
    <nd ref="20174"/>
    <nd ref="20175"/>
    <nd ref="20176"/>
    <nd ref="20177"/>
    <nd ref="20178"/>
    <nd ref="20167"/>
    <tag k="highway" v="secondary"/>
    <tag k="junction" v="roundabout"/>
  </way>
  <way id="3017" version="1">
    <nd ref="20062"/>
    <nd ref="20167"/>
    <tag k="highway" v="secondary"/>
    <tag k="maxspeed" v="50"/>
    <tag k="name" v="Westtangente"/>
  </way>
  <way id="3018" version="1">
    <nd ref="20173"/>
    <nd ref="20179"/>
    <nd ref="20180"/>
    <nd ref="20181"/>
    <nd ref="20182"/>
    <nd ref="20183"/>
    <nd ref="20184"/>
    <nd ref="20185"/>
    <nd ref="20186"/>
    <nd ref="20187"/>
    <nd ref="20188"/>
    <nd ref="20189"/>
    <tag k="highway" v="secondary"/>
    <tag k="maxspeed" v="70"/>
    <tag k="name" v="Westtangente"/>
  </way>
  <way id="3019" version="1">
    <nd ref="20176"/>
    <nd ref="20190"/>
    <tag k="highway" v="residential"/>
    <tag k="name" v="Am Sportplatz"/>
  </way>
  <way id="3020" version="1">
    <nd ref="20191"/>
    <nd ref="20192"/>
    <nd ref="20193"/>
    <tag k="highway" v="footway"/>
    <tag k="name" v="Stadtpark"/>
  </way>
  <way id="3021" version="1">
    <nd ref="20194"/>
    <nd ref="20195"/>
    <tag k="highway" v="service"/>
    <tag k="access" v="private"/>
    <tag k="name" v="Hofzufahrt"/>
  </way>
</osm>
