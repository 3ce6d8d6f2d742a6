<?xml version="1.0" encoding="utf-8"?>
<!DOCTYPE TS>
<TS version="2.1" language="sk_SK" sourcelanguage="en">
  <context>
    <name>TinEdgeDetection</name>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>No input meshes were given: add one or more mesh layers or PLY, OBJ, STL or OFF files.</source>
      <translation>Neboli zadané žiadne vstupné siete: pridajte jednu alebo viac vrstiev sietí alebo súborov PLY, OBJ, STL či OFF.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Angle histograms and threshold suggestion</source>
      <translation>Histogramy uhlov a návrh prahovej hodnoty</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Counts are exact over all interior edges, at any mesh size. The paper's level-1 totals (1,048,575 edges in every dataset) are the row limit of a spreadsheet (2²⁰ − 1 rows), not the real count: a TIN of 1,000,000 faces has about 1,500,000 interior edges (three edges a face, nearly all shared by two faces), so its totals and percentages differ from the paper's Tab. 5.</source>
      <translation>Počty sú presné a zahŕňajú všetky vnútorné hrany pri akejkoľvek veľkosti siete. Súčty úrovne 1 v článku (1,048,575 hrán v každom súbore údajov) sú limitom počtu riadkov tabuľkového procesora (2²⁰ − 1 riadkov), nie skutočným počtom: TIN s 1,000,000 trojuholníkov má asi 1,500,000 vnútorných hrán (tri hrany na trojuholník, takmer všetky zdieľané dvoma trojuholníkmi), takže jej súčty a percentá sa líšia od Tab. 5 v článku.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Histograms of the dihedral angles of one or more TINs — for example the levels of a decimation — to choose the threshold of &lt;i&gt;Detect edges&lt;/i&gt;, as the paper's Fig. 7–9 and Tab. 5 do. For each level the HTML report shows the relative frequency of the angles (bars), their cumulative distribution (line, second axis), the threshold as a black dashed line and every suggested threshold; a last plot overlays the CDFs of all levels. Tables give the bins and, per level, the faces, interior edges, edges above the threshold, mean, median, 90th/95th/99th percentiles and the suggestions.&lt;br&gt;&lt;br&gt;The meshes are read, cleaned, peeled and measured exactly as &lt;i&gt;Detect edges&lt;/i&gt; does, so the counts and the percentage above a threshold equal its output for the same mesh. Bins are closed on the right, [0, w], (w, 2w], …, so the CDF at a bin end is the share of edges at or below that angle.&lt;br&gt;&lt;br&gt;{}&lt;br&gt;&lt;br&gt;Threshold suggestions, side by side because on real terrain they disagree:&lt;ul&gt;{}&lt;/ul&gt;The default suggestion is the top 5 %: against synthetic surveys with known breaklines it has the best F1 of the suggestions over the decimation levels, and on the quarry sample it proposes the paper's 35°. Rosin's threshold is the noise floor: below it lie the near-coplanar edges of smooth ground and noise, above it breaklines and rough ground alike, so it bounds the threshold from below. Otsu assumes two classes, the MAD rule Gaussian noise and a k. With the suggestion comes a low threshold for hysteresis, half of it, which &lt;i&gt;Detect edges&lt;/i&gt; uses by default. The output &lt;i&gt;Suggested threshold&lt;/i&gt; (first level, chosen method) can feed &lt;i&gt;Detect edges&lt;/i&gt; in a model.</source>
      <translation>Histogramy uhlov medzi normálami jednej alebo viacerých sietí TIN — napríklad úrovní decimácie — na výber prahovej hodnoty pre algoritmus &lt;i&gt;Detekcia hrán&lt;/i&gt;, ako v obr. 7–9 a Tab. 5 v článku. Pre každú úroveň zobrazuje správa HTML relatívnu početnosť uhlov (stĺpce), ich kumulatívnu distribučnú funkciu (čiara, druhá os), prahovú hodnotu ako čiernu prerušovanú čiaru a všetky navrhnuté prahové hodnoty; posledný graf prekrýva CDF všetkých úrovní. Tabuľky uvádzajú intervaly a pre každú úroveň trojuholníky, vnútorné hrany, hrany nad prahovou hodnotou, priemer, medián, 90./95./99. percentil a návrhy.&lt;br&gt;&lt;br&gt;Siete sa načítajú, vyčistia, odlúpia a zmerajú presne tak ako v algoritme &lt;i&gt;Detekcia hrán&lt;/i&gt;, takže počty a percento nad prahovou hodnotou sa zhodujú s jeho výstupom pre tú istú sieť. Intervaly sú sprava uzavreté, [0, w], (w, 2w], …, takže CDF na konci intervalu je podiel hrán s uhlom menším alebo rovným tomuto uhlu.&lt;br&gt;&lt;br&gt;{}&lt;br&gt;&lt;br&gt;Návrhy prahovej hodnoty sú uvedené vedľa seba, pretože na skutočnom teréne sa líšia:&lt;ul&gt;{}&lt;/ul&gt;Predvolený je návrh horných 5 %: na syntetických meraniach so známymi lomovými čiarami má spomedzi návrhov najlepšie F1 naprieč úrovňami decimácie a na vzorke lomu navrhuje 35° ako článok. Rosinova prahová hodnota je hladina šumu: pod ňou ležia takmer koplanárne hrany hladkého terénu a šum, nad ňou lomové čiary aj drsný terén, preto ohraničuje prahovú hodnotu zdola. Otsu predpokladá dve triedy, pravidlo MAD gaussovský šum a k. S návrhom prichádza aj nízka prahová hodnota pre hysteréziu, jeho polovica, ktorú &lt;i&gt;Detekcia hrán&lt;/i&gt; predvolene používa. Výstup &lt;i&gt;Navrhnutá prahová hodnota&lt;/i&gt; (prvá úroveň, zvolená metóda) môže v modeli slúžiť ako vstup algoritmu &lt;i&gt;Detekcia hrán&lt;/i&gt;.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Input TIN meshes (levels)</source>
      <translation>Vstupné siete TIN (úrovne)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>One or more TINs, as mesh layers or PLY, OBJ, STL or OFF files, in level order, finest first: for example the input TIN and the decimation algorithm's levels (its Level files output). Each becomes one level of the report.</source>
      <translation>Jedna alebo viac sietí TIN ako vrstvy sietí alebo súbory PLY, OBJ, STL či OFF, v poradí úrovní od najjemnejšej: napríklad vstupná TIN a úrovne z algoritmu decimácie (jeho výstup Súbory úrovní). Každá sa stane jednou úrovňou správy.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Bin width (degrees)</source>
      <translation>Šírka intervalu (stupne)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Width of the histogram bins; the paper's figures use 1°.</source>
      <translation>Šírka intervalov histogramu; obrázky v článku používajú 1°.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Threshold angle to mark and count (degrees)</source>
      <translation>Prahová hodnota uhla na vyznačenie a spočítanie (stupne)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Drawn as a black dashed line and counted on every level (edges above it, and their percentage). Empty: the first level's suggested threshold (by the method below) is used for all levels.</source>
      <translation>Vykreslí sa ako čierna prerušovaná čiara a na každej úrovni sa spočítajú hrany nad ňou a ich percento. Prázdne: pre všetky úrovne sa použije navrhnutá prahová hodnota prvej úrovne (podľa metódy nižšie).</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggestion to output</source>
      <translation>Návrh na výstup</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Which suggestion becomes the output Suggested threshold (and the threshold, when none is given). All of them are computed, tabulated and drawn.</source>
      <translation>Ktorý návrh sa stane výstupom Navrhnutá prahová hodnota (a prahovou hodnotou, ak nie je zadaná). Všetky sa vypočítajú, uvedú v tabuľkách a vykreslia.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>k of median + k·1.4826·MAD</source>
      <translation>k pre medián + k·1,4826·MAD</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>How many robust standard deviations above the median angle (default 3).</source>
      <translation>Koľko robustných smerodajných odchýlok nad mediánom uhlov (predvolene 3).</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>p of the top p % rule</source>
      <translation>p pre pravidlo horných p %</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>The share of the steepest edges that the top-p rule keeps, in percent (default 5).</source>
      <translation>Podiel najstrmších hrán, ktorý pravidlo horných p % ponechá, v percentách (predvolene 5).</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>The CRS of the meshes' coordinates. Empty: each mesh layer's CRS, else the CRS stored in a PLY written by this plugin, else the project CRS.</source>
      <translation>SRS súradníc sietí. Prázdne: SRS každej vrstvy siete, inak SRS uložený v súbore PLY zapísanom týmto zásuvným modulom, inak SRS projektu.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Report</source>
      <translation>Správa</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>HTML files (*.html)</source>
      <translation>Súbory HTML (*.html)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>A stand-alone HTML page: the summary tables and the figures, embedded as SVG.</source>
      <translation>Samostatná stránka HTML: súhrnné tabuľky a obrázky vložené ako SVG.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Figure as PNG or SVG</source>
      <translation>Obrázok ako PNG alebo SVG</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>PNG image (*.png);;SVG image (*.svg)</source>
      <translation>Obrázok PNG (*.png);;Obrázok SVG (*.svg)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>All levels' panels and the CDF overlay in one image, by the file's extension.</source>
      <translation>Panely všetkých úrovní a prekrytie CDF v jednom obrázku, formát podľa prípony súboru.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Histogram bins</source>
      <translation>Intervaly histogramu</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>A table without geometry: level, bin_start, bin_end, count, relative_frequency and cumulative (the share of the level's edges at or below bin_end).</source>
      <translation>Tabuľka bez geometrie: level, bin_start, bin_end, count, relative_frequency a cumulative (podiel hrán úrovne s uhlom menším alebo rovným bin_end).</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Summary per level</source>
      <translation>Súhrn podľa úrovní</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>A table without geometry, one row a level: mesh, faces, interior edges, threshold, edges above it and their percentage, mean, median, p90, p95, p99 and each suggested threshold (as the paper's Tab. 5).</source>
      <translation>Tabuľka bez geometrie, jeden riadok na úroveň: sieť, trojuholníky, vnútorné hrany, prahová hodnota, hrany nad ňou a ich percento, priemer, medián, p90, p95, p99 a každá navrhnutá prahová hodnota (ako Tab. 5 v článku).</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggested threshold (first level, chosen method)</source>
      <translation>Navrhnutá prahová hodnota (prvá úroveň, zvolená metóda)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggested low threshold for hysteresis (half the suggested)</source>
      <translation>Navrhnutá nízka prahová hodnota pre hysteréziu (polovica navrhnutej)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Threshold marked and counted</source>
      <translation>Vyznačená a spočítaná prahová hodnota</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Edges above the threshold, first level (%)</source>
      <translation>Hrany nad prahovou hodnotou, prvá úroveň (%)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggested threshold, first level: {}</source>
      <translation>Navrhnutá prahová hodnota, prvá úroveň: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>No input meshes were given.</source>
      <translation>Neboli zadané žiadne vstupné siete.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>The figure can be written as PNG or SVG: use a .png or .svg file, not {}</source>
      <translation>Obrázok možno zapísať ako PNG alebo SVG: použite súbor .png alebo .svg, nie {}</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>No threshold given: the first level's {} suggestion, {:.4g}°, is marked and counted on every level.</source>
      <translation>Prahová hodnota nie je zadaná: návrh metódy {} pre prvú úroveň, {:.4g}°, sa vyznačí a spočíta na každej úrovni.</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Cannot write the report: {}</source>
      <translation>Správu nemožno zapísať: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggested for detection: threshold {:.4g}°, low threshold for hysteresis {:.4g}° (the first level's {} suggestion and half of it).</source>
      <translation>Návrh pre detekciu: prahová hodnota {:.4g}°, nízka prahová hodnota pre hysteréziu {:.4g}° (návrh {} prvej úrovne a jeho polovica).</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Levels</source>
      <translation>Úrovne</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Bin width</source>
      <translation>Šírka intervalu</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <location filename="../core/report.py" />
      <source>Threshold</source>
      <translation>Prahová hodnota</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source> (the first level's {} suggestion)</source>
      <translation> (návrh metódy {} pre prvú úroveň)</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Suggestion parameters</source>
      <translation>Parametre návrhov</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>k = {:g}, p = {:g} %</source>
      <translation>k = {:g}, p = {:g} %</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Made by</source>
      <translation>Vytvorené</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Level {} ({}): {}</source>
      <translation>Úroveň {} ({}): {}</translation>
    </message>
    <message>
      <location filename="../algorithms/angle_histogram.py" />
      <source>Level {}: {:,} faces, {:,} interior edges, {:,} above {:.4g}° ({:.2f} %); median {:.2f}°, p95 {:.2f}°; suggestions: {}</source>
      <translation>Úroveň {}: {:,} trojuholníkov, {:,} vnútorných hrán, {:,} nad {:.4g}° ({:.2f} %); medián {:.2f}°, p95 {:.2f}°; návrhy: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>TIN creation and decimation</source>
      <translation>Tvorba a decimácia TIN</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Edge detection</source>
      <translation>Detekcia hrán</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <location filename="../algorithms/inputs.py" />
      <source>No input mesh was given.</source>
      <translation>Nebola zadaná vstupná sieť.</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>The low threshold ({:g}°) lies above the threshold angle ({:g}°): give it below, or 0 for no hysteresis.</source>
      <translation>Nízky prah ({:g}°) leží nad prahovým uhlom ({:g}°): zadajte ho nižší, alebo 0 bez hysterézie.</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Canceled: nothing this run wrote is kept, and what was there before is unchanged.</source>
      <translation>Zrušené: nič, čo tento beh zapísal, sa neponechá a to, čo tu bolo predtým, zostáva nezmenené.</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Not enough memory for this mesh.</source>
      <translation>Pre túto sieť nie je dostatok pamäte.</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Cannot write or read {}: {}</source>
      <translation>Nemožno zapísať ani načítať {}: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>{}: {}</source>
      <translation>{}: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>Written:</source>
      <translation>Zapísané:</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <location filename="../algorithms/cleaning.py" />
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Reading {}</source>
      <translation>Načítava sa {}</translation>
    </message>
    <message>
      <location filename="../algorithms/base.py" />
      <source>No second process: {}</source>
      <translation>Bez druhého procesu: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Decimate mesh into levels (QECD)</source>
      <translation>Decimácia siete na úrovne (QECD)</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Simplifies a TIN into a sequence of levels of detail with MeshLab's Quadric Edge Collapse Decimation (Garland and Heckbert's quadric error metrics), run through pymeshlab, so that the results are MeshLab's own, as in 'Edge detection using triangular network decimation'.&lt;br&gt;&lt;br&gt;Each level is decimated from the one before. The paper's sequences were '1000000, 0.2, 0.2, 0.2, 0.2' (a target of 1,000,000 faces, then 20 % of the previous level four times) and '1000000, 0.1, 0.1, 0.1'.&lt;br&gt;&lt;br&gt;Every level is written as a binary PLY named after its face count, with the CRS in its header, and loaded as a mesh layer. The level table lists the vertices and faces of the input and of each level (the paper's Tab. 3 and 4). The mesh is moved to a local origin for the decimation, so the result does not depend on where the data lies on the national grid.&lt;br&gt;&lt;br&gt;pymeshlab runs in a separate Python process (it cannot be loaded beside QGIS). That Python is found beside QGIS's own; {} can name another one.</source>
      <translation>Zjednoduší TIN na postupnosť úrovní podrobnosti metódou Quadric Edge Collapse Decimation programu MeshLab (kvadratické chybové metriky Garlanda a Heckberta), spustenou cez pymeshlab, takže výsledky sú rovnaké ako v samotnom programe MeshLab, ako v článku „Detekcia hrán pomocou zjednodušenia trojuholníkovej siete“.&lt;br&gt;&lt;br&gt;Každá úroveň sa decimuje z predchádzajúcej. Postupnosti v článku boli '1000000, 0.2, 0.2, 0.2, 0.2' (cieľ 1,000,000 trojuholníkov, potom štyrikrát 20 % predchádzajúcej úrovne) a '1000000, 0.1, 0.1, 0.1'.&lt;br&gt;&lt;br&gt;Každá úroveň sa zapíše ako binárny PLY pomenovaný podľa počtu trojuholníkov, so SRS v hlavičke, a načíta sa ako vrstva siete. Tabuľka úrovní uvádza vrcholy a trojuholníky vstupu a každej úrovne (Tab. 3 a 4 v článku). Na decimáciu sa sieť presunie do lokálneho počiatku, takže výsledok nezávisí od toho, kde údaje ležia v národnom súradnicovom systéme.&lt;br&gt;&lt;br&gt;pymeshlab beží v samostatnom procese Pythonu (nemožno ho načítať vedľa QGIS). Tento Python sa hľadá vedľa vlastného Pythonu QGIS; iný môže určiť nastavenie {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/detect_edges.py" />
      <source>Input TIN mesh</source>
      <translation>Vstupná sieť TIN</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>The levels to make, separated by commas: a whole number of 1 or more is a target face count, a number below 1 (or a percentage such as 20 %) a share of the previous level's faces. One level is the common case; the paper used '1000000, 0.2, 0.2, 0.2, 0.2'.</source>
      <translation>Úrovne, ktoré sa majú vytvoriť, oddelené čiarkami: celé číslo 1 alebo väčšie je cieľový počet trojuholníkov, číslo menšie ako 1 (alebo percento, napr. 20 %) podiel trojuholníkov predchádzajúcej úrovne. Bežným prípadom je jedna úroveň; článok použil '1000000, 0.2, 0.2, 0.2, 0.2'.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Preserve boundary</source>
      <translation>Zachovať okraj</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Lock the vertices on the mesh's outer and hole boundaries, so the outline stays exactly the TIN's. Its cost at coarse levels: a level cannot have fewer faces than the outline has vertices, so on a TIN of a few hundred thousand faces or less the last levels of the paper's sequence stop far above their targets, in fans of long triangles from the outline whose steep-looking edges run across flat ground. Off (the default), the outline simplifies under the boundary preserving weight, as the outline of the paper's Tab. 3 did, and the level table gives how far it strays from the TIN's (outline_deviation).</source>
      <translation>Uzamkne vrcholy na vonkajšom okraji siete a na okrajoch otvorov, takže obrys zostane presne obrysom TIN. Cena na hrubých úrovniach: úroveň nemôže mať menej trojuholníkov, než má obrys vrcholov, takže na TIN s niekoľkými stovkami tisíc trojuholníkov alebo menej sa posledné úrovne postupnosti z článku zastavia vysoko nad svojimi cieľmi, vo vejároch dlhých trojuholníkov z obrysu, ktorých strmo vyzerajúce hrany vedú cez rovný terén. Vypnuté (predvolené): obrys sa zjednodušuje podľa váhy zachovania okraja, ako obrys v Tab. 3 článku, a tabuľka úrovní uvádza, ako ďaleko sa odchýli od obrysu TIN (outline_deviation).</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>The CRS of the mesh coordinates, written into every level. Empty: the mesh layer's CRS, else the CRS stored in a PLY written by this plugin, else the project CRS.</source>
      <translation>SRS súradníc siete, zapísaný do každej úrovne. Prázdne: SRS vrstvy siete, inak SRS uložený v súbore PLY zapísanom týmto zásuvným modulom, inak SRS projektu.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Output folder for the levels</source>
      <translation>Výstupný priečinok pre úrovne</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>One binary PLY per level is written here, named &lt;input&gt;_level&lt;n&gt;_&lt;faces&gt;faces.ply.</source>
      <translation>Pre každú úroveň sa sem zapíše jeden binárny PLY s názvom &lt;input&gt;_level&lt;n&gt;_&lt;faces&gt;faces.ply.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Level table</source>
      <translation>Tabuľka úrovní</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>A table without geometry, one row for the original (level 0) and one per level (the paper's Tab. 3): level, step as given, vertices and faces as written, the faces removed after MeshLab (both sides of back-to-back flaps its collapses leave, and duplicates; on the original: the cleaning on reading), the folded faces (facing down against the rest: the surface folded over itself), the boundary edges and the outline deviation: the largest distance in plan between the level's outline and the original's (Hausdorff, in map units).</source>
      <translation>Tabuľka bez geometrie, jeden riadok pre pôvodnú sieť (úroveň 0) a jeden na každú úroveň (Tab. 3 v článku): úroveň, krok v zadanom tvare, vrcholy a trojuholníky v zapísanom stave, trojuholníky odstránené po spracovaní v MeshLab (obe strany dvojíc trojuholníkov priliehajúcich rubom k sebe, ktoré po sebe jeho kolapsy hrán zanechávajú, a duplicity; pri pôvodnej sieti: čistenie pri načítaní), preložené trojuholníky (otočené lícom nadol oproti zvyšku: povrch preložený sám cez seba), okrajové hrany a odchýlka obrysu: najväčšia vzdialenosť v pôdoryse medzi obrysom úrovne a obrysom pôvodnej siete (Hausdorffova, v mapových jednotkách).</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Level files</source>
      <translation>Súbory úrovní</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Last level</source>
      <translation>Posledná úroveň</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Vertices of the last level</source>
      <translation>Vrcholy poslednej úrovne</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Faces of the last level</source>
      <translation>Trojuholníky poslednej úrovne</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Quality threshold</source>
      <translation>Prahová hodnota kvality</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Penalises badly shaped faces, from 0 (accept any face) to 1; a face of quality below the threshold is penalised in proportion to its shape. MeshLab's default: 0.3.</source>
      <translation>Penalizuje zle tvarované trojuholníky, od 0 (prijme akýkoľvek trojuholník) po 1; trojuholník s kvalitou pod prahovou hodnotou sa penalizuje úmerne svojmu tvaru. Predvolené v MeshLab: 0.3.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Boundary preserving weight</source>
      <translation>Váha zachovania okraja</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>With Preserve boundary off, the importance of the outline: 1 is the same as the rest of the mesh, more keeps the outline nearer the TIN's but leaves fans of long triangles from it at coarse levels. 10 here, raised by the outline rule where a level needs more. MeshLab's default: 1.</source>
      <translation>Pri vypnutom zachovaní okraja dôležitosť obrysu: 1 znamená rovnakú ako zvyšok siete, vyššia hodnota drží obrys bližšie k obrysu TIN, no na hrubých úrovniach z neho nechá vejáre dlhých trojuholníkov. Tu 10, pravidlo obrysu ju zvýši tam, kde to úroveň potrebuje. Predvolené v MeshLab: 1.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Planar simplification weight</source>
      <translation>Váha rovinného zjednodušenia</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>With planar simplification on, how strongly triangles in flat regions are kept; lower simplifies flat areas more. MeshLab's default: 0.001.</source>
      <translation>Pri zapnutom rovinnom zjednodušení určuje, ako silno sa zachovávajú trojuholníky v rovinných oblastiach; nižšia hodnota zjednoduší rovinné oblasti viac. Predvolené v MeshLab: 0.001.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Preserve normal</source>
      <translation>Zachovať normálu</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Avoid collapses that flip faces, keeping the surface's orientation. On here for terrain: over four levels of a quarry and an IGN tile it leaves 9 and 8 folded (downward) faces instead of 27 and 52, at about the same vertical distance to the input. MeshLab's default: off.</source>
      <translation>Zabráni kolapsom hrán, ktoré prevracajú trojuholníky, takže sa zachová orientácia povrchu. Pre terén je zapnuté: na štyroch úrovniach lomu a dlaždice IGN ponechá 9 a 8 preložených trojuholníkov (otočených nadol) namiesto 27 a 52, pri približne rovnakej vertikálnej vzdialenosti od vstupu. Predvolené v MeshLab: vypnuté.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Keep the outline within the match tolerance</source>
      <translation>Držať obrys v tolerancii zhody</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>With Preserve boundary off: a level whose outline strays farther from the TIN's than the level's automatic match tolerance (as the edge hierarchy computes it) is decimated again from the same mesh with a ten times heavier outline, at most twice. The lightest weight that keeps the outline near the data leaves the fewest fans: on a dense IGN field, 97 % of level 5's selected edge length lies within 3 m of a level-1 edge, against 34 % at a fixed weight of 100.</source>
      <translation>Pri vypnutom zachovaní okraja: úroveň, ktorej obrys sa od obrysu TIN odchýli viac než automatická tolerancia zhody úrovne (ako ju počíta hierarchia hrán), sa decimuje znova z tej istej siete s desaťnásobnou váhou obrysu, najviac dvakrát. Najľahšia váha, ktorá drží obrys pri dátach, nechá najmenej vejárov: na hustom poli IGN leží 97 % vybranej dĺžky hrán úrovne 5 do 3 m od hrany úrovne 1, oproti 34 % pri pevnej váhe 100.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Preserve topology</source>
      <translation>Zachovať topológiu</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Avoid collapses that change the topology (closing holes, squeezing handles), so the genus stays the same. MeshLab's default: off.</source>
      <translation>Zabráni kolapsom hrán, ktoré menia topológiu (uzatvorenie otvorov, zaškrtenie tunelov), takže rod (genus) zostane rovnaký. Predvolené v MeshLab: vypnuté.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Optimal position of simplified vertices</source>
      <translation>Optimálna poloha zjednodušených vrcholov</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Place each collapsed vertex where the quadric error is least; off: on one of the two original vertices, so the levels keep a subset of the input's vertices. MeshLab's default: on.</source>
      <translation>Každý zlúčený vrchol umiestni tam, kde je kvadratická chyba najmenšia; vypnuté: na jeden z dvoch pôvodných vrcholov, takže úrovne ponechajú podmnožinu vrcholov vstupu. Predvolené v MeshLab: zapnuté.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Planar simplification</source>
      <translation>Rovinné zjednodušenie</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Add constraints that simplify flat parts better: more, better-shaped triangles stay in flat areas. MeshLab's default: off.</source>
      <translation>Pridá obmedzenia, ktoré lepšie zjednodušujú rovinné časti: v rovinných oblastiach zostane viac lepšie tvarovaných trojuholníkov. Predvolené v MeshLab: vypnuté.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Weighted simplification</source>
      <translation>Vážené zjednodušenie</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Use the per-vertex quality as an error amplification weight. MeshLab's default: off.</source>
      <translation>Použije kvalitu vrcholov ako váhu zosilnenia chyby. Predvolené v MeshLab: vypnuté.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Post-simplification cleaning</source>
      <translation>Čistenie po zjednodušení</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>Remove unreferenced vertices and bad faces after each level. MeshLab's default: on.</source>
      <translation>Po každej úrovni odstráni nepoužité vrcholy a chybné trojuholníky. Predvolené v MeshLab: zapnuté.</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>{} {} in patches, then MeshLab QECD</source>
      <translation>{} {} po častiach, potom QECD MeshLabu</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>MeshLab QECD in patches, then along the cuts</source>
      <translation>QECD MeshLabu po častiach, potom pozdĺž rezov</translation>
    </message>
    <message>
      <location filename="../algorithms/decimate_mesh.py" />
      <source>MeshLab QECD</source>
      <translation>QECD MeshLabu</translation>
    </message>
    <message>
      <location filename="../algorithms/decimation.py" />
      <source>Decimation</source>
      <translation>Decimácia</translation>
    </message>
    <message>
      <location filename="../algorithms/decimation.py" />
      <source>Automatic</source>
      <translation>Automaticky</translation>
    </message>
    <message>
      <location filename="../algorithms/decimation.py" />
      <source>Single pass</source>
      <translation>Jedným prechodom</translation>
    </message>
    <message>
      <location filename="../algorithms/decimation.py" />
      <source>In patches</source>
      <translation>Po častiach</translation>
    </message>
    <message>
      <location filename="../algorithms/decimation.py" />
      <source>In patches, fast first reduction</source>
      <translation>Po častiach, s rýchlym prvým zjednodušením</translation>
    </message>
    <message>
      <location filename="../algorithms/decimation.py" />
      <source>Single pass: MeshLab decimates the whole mesh in one process, as in the paper; it needs about 500 bytes of memory a face. In patches: the mesh is cut into patches decimated side by side by MeshLab in several processes (one per core, as the memory allows), each to its share of the first target with its cut vertices kept, joined exactly along the cuts, and one last MeshLab pass along the cuts reaches the exact target; it needs far less memory and uses every core, and its edges are the single pass's. In patches, fast first reduction: fast-simplification's quadric decimation first takes each patch to a quarter of its faces (never below eight times its share of the target), about five times faster than MeshLab, then MeshLab's QECD does the rest; every level is MeshLab's. It needs a first level of at most an eighth of the faces. Automatic: the single pass for meshes of up to 8 million faces that fit in the free memory, else patches, with the fast first reduction where the first level keeps at most an eighth of the faces. An explicit choice is obeyed, or the run stops and says why. The log and the level table say which was used and why.</source>
      <translation>Jedným prechodom: MeshLab decimuje celú sieť v jednom procese, ako v článku; potrebuje asi 500 bajtov pamäte na trojuholník. Po častiach: sieť sa rozreže na časti, ktoré MeshLab decimuje súbežne vo viacerých procesoch (jeden na jadro, ak to pamäť dovolí), každú na jej podiel prvého cieľa so zachovanými vrcholmi rezov, spoja sa presne pozdĺž rezov a posledný prechod MeshLabu pozdĺž rezov dosiahne presný cieľ; potrebuje oveľa menej pamäte, využije všetky jadrá a jej hrany sú hranami jedného prechodu. Po častiach, s rýchlym prvým zjednodušením: kvadrická decimácia knižnice fast-simplification najprv zmenší každú časť na štvrtinu jej trojuholníkov (nikdy nie pod osemnásobok jej podielu cieľa), asi päťkrát rýchlejšie ako MeshLab, a zvyšok urobí QECD MeshLabu; každá úroveň je z MeshLabu. Potrebuje prvú úroveň s najviac osminou trojuholníkov. Automaticky: jedným prechodom pri sieťach do 8 miliónov trojuholníkov, ktoré sa zmestia do voľnej pamäte, inak po častiach, s rýchlym prvým zjednodušením, ak prvá úroveň ponecháva najviac osminu trojuholníkov. Výslovná voľba sa dodrží, alebo sa výpočet zastaví a povie prečo. Protokol a tabuľka úrovní uvádzajú, čo sa použilo a prečo.</translation>
    </message>
    <message>
      <location filename="../algorithms/dependencies.py" />
      <source>TIN Edge Detection needs the Python packages {} installed for QGIS: click Install in the message bar QGIS shows when it starts, or run the algorithm Install Python dependencies (tinedges:installdependencies, also from qgis_process).</source>
      <translation>Detekcia hrán v TIN potrebuje, aby boli pre QGIS nainštalované balíky Pythonu {}: kliknite na Inštalovať v lište správ, ktorú QGIS zobrazí pri spustení, alebo spustite algoritmus Inštalácia závislostí Pythonu (tinedges:installdependencies, aj z qgis_process).</translation>
    </message>
    <message>
      <location filename="../algorithms/dependencies.py" />
      <source>The Python packages could not be installed: {}</source>
      <translation>Balíky Pythonu sa nepodarilo nainštalovať: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Detect edges (dihedral angle)</source>
      <translation>Detekcia hrán (uhol normál)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Finds terrain edges (breaklines such as terrace rims, quarry walls, road cuts and embankments) in a TIN. For every interior edge shared by two triangles it measures the angle between their normals (0° = coplanar) and keeps the edges above the threshold, as in 'Edge detection using triangular network decimation'.&lt;br&gt;&lt;br&gt;The mesh is cleaned first (duplicate vertices merged, duplicate and zero-area faces dropped), and every face of a 2.5D terrain is turned to face up, so that wrongly wound faces do not show as false 180° edges. The slivers and long triangles a Delaunay TIN spans along the data's edge are peeled off first, as the triangulation does. Boundary edges are never candidates; edges shared by more than two faces (non-manifold) are counted in the log.&lt;br&gt;&lt;br&gt;Convex edges are crests and rims, concave edges valleys and toes of slopes. Results are written in the project CRS, or in the mesh's where the project's is geographic (in degrees) or not set; a mesh without a CRS needs one given, or a projected project CRS.</source>
      <translation>Nájde terénne hrany (lomové čiary, napr. okraje terás, steny lomov, zárezy ciest a násypy) v TIN. Pre každú vnútornú hranu zdieľanú dvoma trojuholníkmi zmeria uhol medzi ich normálami (0° = koplanárne) a ponechá hrany nad prahovou hodnotou, ako v článku „Detekcia hrán pomocou zjednodušenia trojuholníkovej siete“.&lt;br&gt;&lt;br&gt;Sieť sa najprv vyčistí (duplicitné vrcholy sa zlúčia, duplicitné trojuholníky a trojuholníky s nulovou plochou sa vypustia) a každý trojuholník 2.5D terénu sa otočí lícom nahor, aby sa nesprávne orientované trojuholníky neprejavili ako falošné hrany s uhlom 180°. Úzke a dlhé trojuholníky, ktoré Delaunayova triangulácia vytvorí pozdĺž okraja údajov, sa najprv odstránia, ako to robí triangulácia. Hraničné hrany nikdy nie sú kandidátmi; hrany zdieľané viac ako dvoma trojuholníkmi (nevarietné hrany) sa uvedú v protokole.&lt;br&gt;&lt;br&gt;Konvexné hrany sú hrebene a okraje, konkávne hrany údolia a päty svahov. Výsledky sa zapíšu v SRS projektu, alebo v SRS siete, ak je SRS projektu geografický (v stupňoch) alebo nenastavený; sieť bez SRS potrebuje zadaný SRS alebo projektovaný SRS projektu.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Edges whose dihedral angle is larger than this are selected. The paper used 30° for vineyard terraces and 35° for a quarry; the angle histogram algorithm helps to choose.</source>
      <translation>Vyberú sa hrany, ktorých uhol medzi normálami je väčší ako táto hodnota. Článok použil 30° pre terasy viníc a 35° pre lom; pri výbere pomôže algoritmus „Histogramy uhlov a návrh prahovej hodnoty“.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Angle accumulated across a narrow strip</source>
      <translation>Uhol nahromadený cez úzky pás</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>For rims rounded over two or three triangles, which no single edge angle shows: compare the threshold with the angle between the faces {:g} median edge lengths to either side of each edge (the sum of the turns along that short cross-profile), and keep an edge only where its own angle is the largest of its two triangles, so that a rounded rim gives one line. 2.5D terrain only. The outputs' angles stay each edge's own.</source>
      <translation>Pre okraje zaoblené cez dva alebo tri trojuholníky, ktoré uhol žiadnej jednotlivej hrany neukáže: prahová hodnota sa porovná s uhlom medzi trojuholníkmi {:g} mediánu dĺžky hrany na oboch stranách každej hrany (súčet zlomov pozdĺž tohto krátkeho priečneho profilu) a hrana sa ponechá len tam, kde je jej vlastný uhol najväčší z hrán jej dvoch trojuholníkov, aby zaoblený okraj dal jednu čiaru. Len pre 2.5D terén. Uhly vo výstupoch zostávajú vlastnými uhlami hrán.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Merge segments into breaklines</source>
      <translation>Spojiť úseky do lomových čiar</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Join connected selected edges of the same convexity into polylines, broken where three or more meet. Each line carries its length and its mean and largest angle. Off: one line per triangle edge.</source>
      <translation>Spojí súvislé vybrané hrany rovnakej konvexnosti do línií, prerušených tam, kde sa stretávajú tri alebo viac hrán. Každá línia nesie svoju dĺžku a priemerný a najväčší uhol. Vypnuté: jedna línia na každú hranu trojuholníka.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Minimum breakline length (map units)</source>
      <translation>Minimálna dĺžka lomovej čiary (mapové jednotky)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>With merging on, drop breaklines shorter than this (isolated noise).</source>
      <translation>Pri zapnutom spájaní vypustí lomové čiary kratšie ako táto hodnota (izolovaný šum).</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Generalise the breaklines</source>
      <translation>Generalizovať lomové čiary</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>With merging on, write each breakline simplified and smoothed instead of along every triangle edge, which zigzags across steep walls: Douglas–Peucker in plan within {:g} median edge length of the mesh, then one smoothing pass that moves a vertex at most half that. The kept vertices are TIN vertices (Z on the surface). Off: the raw merged edges.</source>
      <translation>Pri zapnutom spájaní zapíše každú lomovú čiaru zjednodušenú a vyhladenú namiesto pozdĺž každej hrany trojuholníka, čo sa na strmých stenách kľukatí: Douglas–Peucker v pôdoryse v tolerancii {:g} mediánu dĺžky hrany siete, potom jeden prechod vyhladenia, ktorý posunie vrchol najviac o polovicu z toho. Ponechané vrcholy sú vrcholy TIN (Z na povrchu). Vypnuté: pôvodné spojené hrany.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The CRS of the mesh coordinates. Empty: the mesh layer's CRS, else the CRS stored in a PLY written by this plugin, else the project CRS.</source>
      <translation>SRS súradníc siete. Prázdne: SRS vrstvy siete, inak SRS uložený v súbore PLY zapísanom týmto zásuvným modulom, inak SRS projektu.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>3D lines of the selected edges, with angle, convexity, faces and 3D length.</source>
      <translation>3D línie vybraných hrán s uhlom, konvexnosťou, trojuholníkmi a 3D dĺžkou.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Faces at the edges</source>
      <translation>Trojuholníky pri hranách</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>3D triangles that touch a selected edge, with the largest selected angle at each.</source>
      <translation>3D trojuholníky, ktoré sa dotýkajú vybranej hrany, s najväčším vybraným uhlom pri každom z nich.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Faces at the edges as OBJ</source>
      <translation>Trojuholníky pri hranách ako OBJ</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Wavefront OBJ (*.obj)</source>
      <translation>Wavefront OBJ (*.obj)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>The same triangles as a Wavefront OBJ mesh, as the paper's script exported.</source>
      <translation>Tie isté trojuholníky ako sieť Wavefront OBJ, ako ich exportoval skript z článku.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Edges as DXF</source>
      <translation>Hrany ako DXF</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>DXF (*.dxf)</source>
      <translation>DXF (*.dxf)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>The selected edges as 3D DXF lines, for CAD.</source>
      <translation>Vybrané hrany ako 3D čiary DXF pre CAD.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../core/report.py" />
      <source>Interior edges</source>
      <translation>Vnútorné hrany</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Selected edges</source>
      <translation>Vybrané hrany</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Selected edges (%)</source>
      <translation>Vybrané hrany (%)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Features written</source>
      <translation>Zapísané prvky</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>The threshold angle must lie between 0 and 180 degrees.</source>
      <translation>Prahová hodnota uhla musí byť medzi 0 a 180 stupňami.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} of {:,} interior edges are above {:g}° or above {:g}° joined to them ({:.2f} %)</source>
      <translation>{:,} z {:,} vnútorných hrán je nad {:g}° alebo nad {:g}° s napojením na ne ({:.2f} %)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} of {:,} interior edges are above {:g}° ({:.2f} %)</source>
      <translation>{:,} z {:,} vnútorných hrán je nad {:g}° ({:.2f} %)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} interior edges, {:,} boundary edges, {:,} non-manifold edges</source>
      <translation>{:,} vnútorných hrán, {:,} hraničných hrán, {:,} nevarietných hrán (spoločných pre viac ako dva trojuholníky)</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>2.5D terrain: {:,} faces turned to face up</source>
      <translation>2.5D terén: {:,} trojuholníkov otočených lícom nahor</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Not single-valued in plan: oriented alike with their neighbours, {:,} faces face down (folds such as decimation leaves, or overhangs) or the mesh has vertical faces; {:,} faces flipped</source>
      <translation>Povrch nie je v pôdoryse jednoznačný: pri orientácii zhodnej so susedmi je {:,} trojuholníkov otočených lícom nadol (preloženia, aké zanecháva decimácia, alebo previsy) alebo sieť obsahuje zvislé trojuholníky; prevrátených trojuholníkov: {:,}</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} edges are shared by more than two faces (non-manifold); they are not measured.</source>
      <translation>{:,} hrán zdieľa viac ako dva trojuholníky (sieť tam nie je varietou); tieto hrany sa nemerajú.</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>{:,} edges join faces that cannot be oriented alike (a non-orientable mesh).</source>
      <translation>{:,} hrán spája trojuholníky, ktoré nemožno orientovať rovnako (neorientovateľná sieť).</translation>
    </message>
    <message>
      <location filename="../algorithms/detect_edges.py" />
      <source>Cannot write DXF: {}</source>
      <translation>Nemožno zapísať DXF: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Levels are numbered as in the paper's Tab. 3: the TIN is level 0, and each step of the level sequence makes the next level, 1…n, from the one before it. Each level is logged as it is decimated (its step, faces and vertices), then as it is measured (its faces and the interior edges above its threshold), and last with its match tolerance and the share of level-1 edges that persist to it, against the baselines.</source>
      <translation>Úrovne sú číslované ako v Tab. 3 článku: TIN je úroveň 0 a každý krok postupnosti úrovní vytvorí z predchádzajúcej úrovne ďalšiu, 1…n. Každá úroveň sa v protokole uvádza pri decimácii (jej krok, trojuholníky a vrcholy), potom pri meraní (jej trojuholníky a vnútorné hrany nad jej prahovou hodnotou) a nakoniec s toleranciou zhody a podielom hrán úrovne 1, ktoré do nej pretrvajú, v porovnaní so základmi.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>No input was given: give a TIN mesh or a point cloud to triangulate.</source>
      <translation>Nebol zadaný vstup: zadajte sieť TIN alebo mračno bodov na trianguláciu.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Edge hierarchy across decimation levels</source>
      <translation>Hierarchia hrán naprieč úrovňami decimácie</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The paper's central idea as one run: decimate a TIN into levels of detail (MeshLab's QECD), detect the edges at every level and find which of them survive. Terrace rims and quarry walls stay prominent up to the coarsest level, while minor breaks vanish after the first.&lt;br&gt;&lt;br&gt;Levels are numbered as in the paper's Tab. 3: the TIN is level 0, each step of the sequence makes the next level 1…n, in the file names, the tables, the layers and the log alike. Each edge of level 1 gets a persistence: the last level k up to which it has a match at every level 2…k in turn, a match being an edge of the same convexity, running within {:g}° of its direction, within the level's tolerance of at least {:g} % of its length (1 = no match at level 2). The summary gives, per level, the share of level-1 edges that persist that far, and that share divided by the share of three baselines that reach the level by the same rule: random segments of the same lengths and directions placed uniformly inside the TIN (chance), random edges of level 1's TIN, and level 1's edges bent between half the threshold and the threshold. All levels' edges go into one layer with a level field, coloured as in the paper (level 2 yellow, 3 orange, 4 red, 5 burgundy, level 1 light), and drawn in the 3D view as lines slightly above the surface. The summary table joins the paper's Tab. 3 and Tab. 5; the report shows the angle histograms of every level.&lt;br&gt;&lt;br&gt;Give a mesh, or a point cloud: its ground points are then triangulated first with the triangulation algorithm's defaults.</source>
      <translation>Ústredná myšlienka článku v jednom behu: decimovať TIN na úrovne podrobnosti (QECD v MeshLab), detegovať hrany na každej úrovni a zistiť, ktoré z nich pretrvajú. Okraje terás a steny lomu zostávajú výrazné až po najhrubšiu úroveň, kým menšie lomy terénu po prvej zmiznú.&lt;br&gt;&lt;br&gt;Úrovne sú číslované ako v Tab. 3 článku: TIN je úroveň 0, každý krok postupnosti vytvorí ďalšiu úroveň 1…n, rovnako v názvoch súborov, tabuľkách, vrstvách aj v protokole. Každá hrana úrovne 1 dostane perzistenciu: poslednú úroveň k, po ktorú má zhodu postupne na každej úrovni 2…k, pričom zhodou je hrana rovnakej konvexnosti so smerom odchýleným najviac o {:g}° a ležiaca v tolerancii úrovne aspoň na {:g} % svojej dĺžky (1 = žiadna zhoda na úrovni 2). Súhrn uvádza pre každú úroveň podiel hrán úrovne 1, ktoré pretrvajú až po ňu, a tento podiel vydelený podielom troch porovnávacích základov, ktoré úroveň dosiahnu podľa rovnakého pravidla: náhodných úsečiek rovnakých dĺžok a smerov rovnomerne rozmiestnených vnútri TIN (náhoda), náhodných hrán TIN úrovne 1 a hrán úrovne 1 zalomených medzi polovicou prahovej hodnoty a prahovou hodnotou. Hrany všetkých úrovní idú do jednej vrstvy s poľom úrovne, zafarbené ako v článku (úroveň 2 žltá, 3 oranžová, 4 červená, 5 bordová, úroveň 1 svetlá), a v 3D zobrazení sa vykreslia ako línie mierne nad povrchom. Súhrnná tabuľka spája Tab. 3 a Tab. 5 článku; správa zobrazuje histogramy uhlov každej úrovne.&lt;br&gt;&lt;br&gt;Zadajte sieť alebo mračno bodov: jeho body terénu sa potom najprv striangulujú s predvolenými nastaveniami algoritmu triangulácie.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Input, one of two: TIN mesh</source>
      <translation>Vstup, jeden z dvoch: sieť TIN</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Input, one of two: point cloud to triangulate</source>
      <translation>Vstup, jeden z dvoch: mračno bodov na trianguláciu</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>A LAS/LAZ point cloud used instead of a mesh: its ground points (class 2) are triangulated with the defaults of 'Triangulate ground points'.</source>
      <translation>Mračno bodov LAS/LAZ použité namiesto siete: jeho body terénu (trieda 2) sa striangulujú s predvolenými nastaveniami algoritmu „Triangulácia bodov terénu“.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>As in the decimation algorithm: a whole number is a target face count, a number below 1 a share of the previous level; each step makes one level, level 1 from the TIN (level 0). A first target at or above the input's size leaves the input as it is: level 1 is then the input. The default is the paper's sequence, made for TINs of millions of faces; on a smaller TIN give a sequence whose last level keeps a few hundred faces or more, since levels of a hundred faces hold only a few edges.</source>
      <translation>Ako v algoritme decimácie: celé číslo je cieľový počet trojuholníkov, číslo menšie ako 1 podiel predchádzajúcej úrovne; každý krok vytvorí jednu úroveň, úroveň 1 z TIN (úroveň 0). Prvý cieľ rovný veľkosti vstupu alebo väčší ponechá vstup bez zmeny: úrovňou 1 je potom vstup. Predvolená je postupnosť z článku, určená pre TIN s miliónmi trojuholníkov; pre menší TIN zadajte postupnosť, ktorej posledná úroveň ponechá aspoň niekoľko stoviek trojuholníkov, lebo úrovne so stovkou trojuholníkov majú len zopár hrán.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>One angle for every level</source>
      <translation>Jeden uhol pre všetky úrovne</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Suggested per level (angle histogram)</source>
      <translation>Navrhnutý pre každú úroveň (histogram uhlov)</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>One angle for all levels, as in the paper, or each level's own suggestion from its angle histogram (coarser levels have larger angles).</source>
      <translation>Jeden uhol pre všetky úrovne ako v článku, alebo vlastný návrh každej úrovne z jej histogramu uhlov (hrubšie úrovne majú väčšie uhly).</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>With one angle for every level: edges above it are detected (paper: 30–35°).</source>
      <translation>Pri jednom uhle pre všetky úrovne: zistia sa hrany nad ním (článok: 30–35°).</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Suggestion method</source>
      <translation>Metóda návrhu</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>With suggested thresholds: the histogram method (see 'Angle histograms').</source>
      <translation>Pri navrhnutých prahových hodnotách: metóda histogramu (pozri „Histogramy uhlov a návrh prahovej hodnoty“).</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source> With suggested thresholds, each level's low threshold is half its suggestion instead.</source>
      <translation> Pri navrhnutých prahových hodnotách je dolnou prahovou hodnotou každej úrovne namiesto toho polovica jej návrhu.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Match tolerance (map units, 0 = automatic)</source>
      <translation>Tolerancia zhody (mapové jednotky, 0 = automaticky)</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>How far (in plan) an edge of a coarser level may lie from a level-1 edge and still count as the same edge. 0: half the edge length expected at that level (level 1's median edge length times the square root of the face ratio), since a coarse edge stands for a strip of fine triangles about one coarse edge wide, but at most {:g} times level 1's median edge length: a coarse edge on real structure runs within a few fine spacings of it, and a wider tolerance lets random segments match. The summary gives each level's tolerance.</source>
      <translation>Ako ďaleko (v pôdoryse) môže hrana hrubšej úrovne ležať od hrany úrovne 1, aby sa ešte považovala za tú istú hranu. 0: polovica očakávanej dĺžky hrany na danej úrovni (medián dĺžky hrán úrovne 1 krát odmocnina z pomeru počtov trojuholníkov), keďže hrubá hrana zastupuje pás jemných trojuholníkov široký asi jednu hrubú hranu, najviac však {:g}-násobok mediánu dĺžky hrán úrovne 1: hrubá hrana na skutočnej štruktúre vedie v rámci niekoľkých jemných rozostupov od nej a širšia tolerancia by dovolila zhodu náhodným úsečkám. Súhrn uvádza toleranciu každej úrovne.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Folder for the level meshes</source>
      <translation>Priečinok pre siete úrovní</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The level PLYs (and the TIN of a point cloud) are written here and loaded.</source>
      <translation>Súbory PLY úrovní (a TIN z mračna bodov) sa sem zapíšu a odtiaľto načítajú.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Edges of all levels</source>
      <translation>Hrany všetkých úrovní</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>3D lines of the detected edges of every level: level, angle, convexity, 3D length, and on level 1 the persistence.</source>
      <translation>3D línie detegovaných hrán každej úrovne: úroveň, uhol, konvexnosť, 3D dĺžka a na úrovni 1 perzistencia.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>One row per level (1…n): faces, vertices, interior edges, threshold, the edges above it that are kept and their percent, the match tolerance (the paper's Tab. 3 and 5), the edges above the threshold that the stability check left out (unstable_edges), the folded faces (facing down: where the decimation folded the surface over itself), the percent of level-1 edges that persist to the level, the percent expected by chance, and detected ÷ each baseline: ratio_chance (uniform chance), ratio_tin_edges (random level-1 TIN edges), ratio_bent (level-1 edges bent between half the threshold and the threshold). A baseline of which none persists counts as one persisting, so its ratio is a lower bound.</source>
      <translation>Jeden riadok na úroveň (1…n): trojuholníky, vrcholy, vnútorné hrany, prahová hodnota, ponechané hrany nad ňou a ich percento, tolerancia zhody (Tab. 3 a 5 v článku), hrany nad prahovou hodnotou, ktoré kontrola stability vynechala (unstable_edges), preložené trojuholníky (otočené lícom nadol: kde decimácia preložila povrch sám cez seba), percento hrán úrovne 1, ktoré pretrvajú po danú úroveň, percento očakávané náhodou a pomer detegovaných k jednotlivým porovnávacím základom: ratio_chance (rovnomerná náhoda), ratio_tin_edges (náhodné hrany TIN úrovne 1), ratio_bent (hrany úrovne 1 zalomené medzi polovicou prahovej hodnoty a prahovou hodnotou). Základ, z ktorého nepretrvá nič, sa počíta ako jeden pretrvávajúci, takže jeho pomer je dolnou hranicou.</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>The angle histograms and CDFs of every level, with the thresholds (HTML).</source>
      <translation>Histogramy uhlov a CDF každej úrovne s prahovými hodnotami (HTML).</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Edges detected at level 1</source>
      <translation>Hrany detegované na úrovni 1</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level-1 edges that persist to the coarsest level</source>
      <translation>Hrany úrovne 1, ktoré pretrvajú po najhrubšiu úroveň</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Percent of level-1 edges that persist to the coarsest level</source>
      <translation>Percento hrán úrovne 1, ktoré pretrvajú po najhrubšiu úroveň</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Percent expected by chance at the coarsest level</source>
      <translation>Percento očakávané náhodou na najhrubšej úrovni</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <location filename="../core/hierarchy_run.py" />
      <source>Level {}</source>
      <translation>Úroveň {}</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level {}: {:,} faces, {:,} of {:,} interior edges above {:.2f}°</source>
      <translation>Úroveň {}: {:,} trojuholníkov, {:,} z {:,} vnútorných hrán nad {:.2f}°</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Triangulating the ground points of the point cloud</source>
      <translation>Triangulácia bodov terénu z mračna bodov</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>suggested per level ({})</source>
      <translation>navrhnutá pre každú úroveň ({})</translation>
    </message>
    <message>
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>{:g}° at every level</source>
      <translation>{:g}° na každej úrovni</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Evaluate edges against reference lines</source>
      <translation>Vyhodnotenie hrán voči referenčným líniám</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Measures detected edges against reference breaklines (surveyed, or drawn from an orthophoto), as Heipke et al. (1997) measure road extraction. Both are compared in plan within a buffer: &lt;b&gt;completeness&lt;/b&gt; is the share of the reference length with a detected line within the buffer, &lt;b&gt;correctness&lt;/b&gt; the share of the detected length with the reference within the buffer, &lt;b&gt;quality&lt;/b&gt; the matched detected length over the detected length plus the unmatched reference length, and the &lt;b&gt;RMS offset&lt;/b&gt; the root mean square distance of the matched detected length to the reference.&lt;br&gt;&lt;br&gt;With a level field (the edge hierarchy's 'level'), every level is measured on its own, one row each in the table; the output numbers are those of the lowest level. A buffer of one point spacing is the usual choice.</source>
      <translation>Porovná detegované hrany s referenčnými lomovými čiarami (zameranými alebo zakreslenými z ortofotomapy) tak, ako Heipke et al. (1997) hodnotia extrakciu ciest. Obe sa porovnávajú v pôdoryse v rámci obalovej zóny: &lt;b&gt;úplnosť&lt;/b&gt; je podiel dĺžky referencie, pri ktorej sa v obalovej zóne nachádza detegovaná línia, &lt;b&gt;správnosť&lt;/b&gt; podiel detegovanej dĺžky, pri ktorej sa v obalovej zóne nachádza referencia, &lt;b&gt;kvalita&lt;/b&gt; je priradená detegovaná dĺžka vydelená súčtom detegovanej dĺžky a nepriradenej dĺžky referencie a &lt;b&gt;RMS odchýlka&lt;/b&gt; je stredná kvadratická vzdialenosť priradenej detegovanej dĺžky od referencie.&lt;br&gt;&lt;br&gt;S poľom úrovne (pole 'level' hierarchie hrán) sa každá úroveň meria samostatne, každá v jednom riadku tabuľky; výstupné čísla sú čísla najnižšej úrovne. Obvyklou voľbou je obalová zóna so šírkou rovnou vzdialenosti bodov.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Detected edges</source>
      <translation>Detegované hrany</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>A line layer of detected edges, such as the output of 'Detect edges' or of 'Edge hierarchy across decimation levels'.</source>
      <translation>Líniová vrstva detegovaných hrán, napríklad výstup algoritmu „Detekcia hrán (uhol normál)“ alebo „Hierarchia hrán naprieč úrovňami decimácie“.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Reference lines</source>
      <translation>Referenčné línie</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>The true breaklines, any line layer; it is reprojected to the detected edges' CRS.</source>
      <translation>Skutočné lomové čiary, ľubovoľná líniová vrstva; transformuje sa do SRS detegovaných hrán.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Buffer</source>
      <translation>Obalová zóna</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>How far (in plan, in the detected layer's units) a detected line may lie from the reference and still count as found: one point spacing of the survey is usual.</source>
      <translation>Ako ďaleko (v pôdoryse, v jednotkách detegovanej vrstvy) môže detegovaná línia ležať od referencie, aby sa ešte považovala za nájdenú: obvyklá je hodnota rovná vzdialenosti bodov merania.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Level field</source>
      <translation>Pole úrovne</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>A field that groups the detected edges (the decimation level): each value is measured on its own. Empty, or absent from the layer: all edges together.</source>
      <translation>Pole, ktoré zoskupuje detegované hrany (úroveň decimácie): každá hodnota sa meria samostatne. Prázdne alebo vo vrstve chýba: všetky hrany spolu.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Evaluation table</source>
      <translation>Tabuľka vyhodnotenia</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>One row per level (or one for all edges): detected and reference length, completeness, correctness, quality and RMS offset.</source>
      <translation>Jeden riadok na úroveň (alebo jeden pre všetky hrany): detegovaná a referenčná dĺžka, úplnosť, správnosť, kvalita a RMS odchýlka.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Completeness</source>
      <translation>Úplnosť</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Correctness</source>
      <translation>Správnosť</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Quality</source>
      <translation>Kvalita</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>RMS offset</source>
      <translation>RMS odchýlka</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>Both the detected edges and the reference lines are needed.</source>
      <translation>Potrebné sú detegované hrany aj referenčné línie.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>The detected edges have no field '{}': all of them are measured together</source>
      <translation>Detegované hrany nemajú pole '{}': všetky sa merajú spolu</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>The reference layer holds no line.</source>
      <translation>Referenčná vrstva neobsahuje žiadnu líniu.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>The detected edges hold no line: completeness and quality are 0.</source>
      <translation>Detegované hrany neobsahujú žiadnu líniu: úplnosť a kvalita sú 0.</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>{}: completeness {:.3f}, correctness {:.3f}, quality {:.3f}, RMS offset {:.3f}</source>
      <translation>{}: úplnosť {:.3f}, správnosť {:.3f}, kvalita {:.3f}, RMS odchýlka {:.3f}</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>The layer {} has coordinates that are not numbers (NaN or infinite).</source>
      <translation>Vrstva {} má súradnice, ktoré nie sú čísla (NaN alebo nekonečno).</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>The reference lines cannot be brought from their CRS ({}) to the detected edges' ({}): give the reference layer its true CRS (Layer Properties &gt; Source).</source>
      <translation>Referenčné línie nemožno previesť z ich CRS ({}) do CRS detegovaných hrán ({}): zadajte referenčnej vrstve jej skutočný CRS (Vlastnosti vrstvy &gt; Zdroj).</translation>
    </message>
    <message>
      <location filename="../algorithms/evaluate_edges.py" />
      <source>none</source>
      <translation>žiadny</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>{} must be a finite number, not {}.</source>
      <translation>{} musí byť konečné číslo, nie {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>{}: '{}' is not a coordinate reference system QGIS knows. Give one such as EPSG:5514, or leave it empty.</source>
      <translation>{}: '{}' nie je súradnicový referenčný systém, ktorý QGIS pozná. Zadajte napríklad EPSG:5514 alebo nechajte pole prázdne.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>{} is a folder, not a point cloud file.</source>
      <translation>{} je priečinok, nie súbor mračna bodov.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <location filename="../core/pointcloud.py" />
      <source>Point cloud file not found: {}</source>
      <translation>Súbor mračna bodov sa nenašiel: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>'{}' takes a point layer, but {} is {}.</source>
      <translation>'{}' očakáva bodovú vrstvu, ale {} je {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>'{}' takes a line layer, but {} is {}.</source>
      <translation>'{}' očakáva líniovú vrstvu, ale {} je {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>'{}' takes a polygon layer, but {} is {}.</source>
      <translation>'{}' očakáva polygónovú vrstvu, ale {} je {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>a point layer</source>
      <translation>bodová vrstva</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>a line layer</source>
      <translation>líniová vrstva</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>a polygon layer</source>
      <translation>polygónová vrstva</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>a table without geometries</source>
      <translation>tabuľka bez geometrií</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>{} is a point cloud (LAS/LAZ), but '{}' takes a TIN mesh: a mesh layer or a PLY, OBJ, STL or OFF file. Triangulate the point cloud first with 'Triangulate ground points' (tinedges:triangulateground), or give it to 'Edge hierarchy across decimation levels' (tinedges:edgehierarchy), which triangulates it itself.</source>
      <translation>{} je mračno bodov (LAS/LAZ), ale '{}' očakáva sieť TIN: vrstvu siete alebo súbor PLY, OBJ, STL či OFF. Mračno bodov najprv triangulujte algoritmom 'Triangulácia bodov terénu' (tinedges:triangulateground) alebo ho zadajte algoritmu 'Hierarchia hrán naprieč úrovňami decimácie' (tinedges:edgehierarchy), ktorý ho trianguluje sám.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>{} is a folder, not a mesh file.</source>
      <translation>{} je priečinok, nie súbor siete.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <location filename="../core/mesh_io.py" />
      <source>Mesh file not found: {}</source>
      <translation>Súbor siete sa nenašiel: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>Unsupported mesh format: {}. Use PLY, OBJ, STL or OFF.</source>
      <translation>Nepodporovaný formát siete: {}. Použite PLY, OBJ, STL alebo OFF.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>Cannot read {}: {}</source>
      <translation>Nemožno načítať {}: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>The data has no CRS: the project's, {}, is used.</source>
      <translation>Údaje nemajú SRS: použije sa SRS projektu, {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>The data has no CRS and the project's is not projected: set a projected CRS for the project.</source>
      <translation>Údaje nemajú SRS a SRS projektu nie je projektovaný: nastavte projektu projektovaný SRS.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>The data has no CRS and the project's is not projected: give the data's CRS in '{}' (for example EPSG:2154), or set a projected CRS for the project.</source>
      <translation>Údaje nemajú SRS a SRS projektu nie je projektovaný: zadajte SRS údajov v parametri „{}“ (napríklad EPSG:2154) alebo nastavte projektu projektovaný SRS.</translation>
    </message>
    <message>
      <location filename="../algorithms/inputs.py" />
      <source>The data is in a geographic CRS ({}), in degrees: with heights in metres, the angles between triangles would be meaningless. Reproject it to a projected CRS (for example the national grid or UTM, in metres) first.</source>
      <translation>Údaje sú v geografickom SRS ({}), v stupňoch: pri výškach v metroch by uhly medzi trojuholníkmi nemali zmysel. Najprv ich transformujte do projekčného SRS (napríklad národného súradnicového systému alebo UTM, v metroch).</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Install Python dependencies</source>
      <translation>Inštalácia závislostí Pythonu</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Installs the Python packages the plugin needs ({}, at the versions it was tested with) with QGIS's own Python and pip, into a folder of the QGIS profile that upgrading the plugin keeps. numpy stays QGIS's. Needs a connection to the Python package index, or a folder of wheels (offline).</source>
      <translation>Nainštaluje balíky Pythonu, ktoré zásuvný modul potrebuje ({}, vo verziách, s ktorými bol testovaný), pomocou vlastného Pythonu a pipu QGIS do priečinka profilu QGIS, ktorý sa pri aktualizácii zásuvného modulu zachová. numpy zostáva z QGIS. Potrebuje pripojenie k indexu balíkov Pythonu alebo priečinok so súbormi wheel (offline).</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Wheelhouse folder (offline install)</source>
      <translation>Priečinok so súbormi wheel (inštalácia offline)</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>A folder with the packages' wheel files (made with pip download --no-deps -r requirements.txt); pip then installs from it alone, without the network. Default: the provider setting, else the TINEDGES_WHEELHOUSE environment variable.</source>
      <translation>Priečinok so súbormi wheel balíkov (vytvorenými príkazom pip download --no-deps -r requirements.txt); pip potom inštaluje len z neho, bez siete. Predvolené: nastavenie poskytovateľa, inak premenná prostredia TINEDGES_WHEELHOUSE.</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Reinstall</source>
      <translation>Preinštalovať</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Install again even when every package is already there at its version.</source>
      <translation>Nainštalovať znova, aj keď je každý balík už prítomný v požadovanej verzii.</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Packages folder</source>
      <translation>Priečinok balíkov</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Installed packages</source>
      <translation>Nainštalované balíky</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>The wheelhouse folder {} does not exist.</source>
      <translation>Priečinok s wheel balíkmi {} neexistuje.</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Every package is installed at its version ({}).</source>
      <translation>Všetky balíky sú nainštalované v požadovanej verzii ({}).</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Installing {} into {}</source>
      <translation>Inštaluje sa {} do {}</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Cannot replace {}: {}; restart QGIS and run this again.</source>
      <translation>Nemožno nahradiť {}: {}; reštartujte QGIS a spustite to znova.</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>Cannot write {}: {}.</source>
      <translation>Nemožno zapísať {}: {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/install_dependencies.py" />
      <source>The packages were installed into {}, but Python still finds {} first; restart QGIS.</source>
      <translation>Balíky sa nainštalovali do {}, ale Python stále najprv nachádza {}; reštartujte QGIS.</translation>
    </message>
    <message>
      <location filename="../algorithms/layer_copy.py" />
      <source>{} is not a GeoPackage, so no layer can be added to it: choose another file</source>
      <translation>{} nie je GeoPackage, preto doň nemožno pridať vrstvu: zvoľte iný súbor</translation>
    </message>
    <message>
      <location filename="../algorithms/layer_copy.py" />
      <source>{} is being written by another program; run this again once it has finished</source>
      <translation>Do {} práve zapisuje iný program; spustite to znova, keď skončí</translation>
    </message>
    <message>
      <location filename="../algorithms/layer_copy.py" />
      <source>{} cannot be read: {}</source>
      <translation>{} nemožno prečítať: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/layer_copy.py" />
      <source>Could not add the layer {} to {}: {}</source>
      <translation>Vrstvu {} sa nepodarilo pridať do {}: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/layer_copy.py" />
      <source>{} could not be written completely ({} of {} features): {}</source>
      <translation>{} sa nepodarilo zapísať celý ({} z {} prvkov): {}</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>TIN meshes (*.ply *.obj *.stl *.off)</source>
      <translation>Siete TIN (*.ply *.obj *.stl *.off)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>LAS, LAZ and COPC point clouds (*.las *.laz *.copc.laz)</source>
      <translation>Mračná bodov LAS, LAZ a COPC (*.las *.laz *.copc.laz)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>LAS, LAZ and COPC tiles, virtual point clouds (*.las *.laz *.copc.laz *.vpc)</source>
      <translation>Dlaždice LAS, LAZ a COPC, virtuálne mračná bodov (*.las *.laz *.copc.laz *.vpc)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>A TIN as a mesh layer, or a mesh file (PLY, OBJ, STL or OFF), such as the output of the triangulation or decimation algorithms.</source>
      <translation>TIN ako vrstva siete alebo súbor siete (PLY, OBJ, STL alebo OFF), napríklad výstup algoritmov triangulácie alebo decimácie.</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>All</source>
      <translation>Všetky</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Convex only (crests, rims)</source>
      <translation>Len konvexné (hrebene, okraje)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Concave only (valleys, toes)</source>
      <translation>Len konkávne (údolia, päty svahov)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Edges to keep</source>
      <translation>Ponechať hrany</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Convex edges bend down (a terrace rim), concave edges bend up (the foot of a wall).</source>
      <translation>Konvexné hrany sa lámu nadol (okraj terasy), konkávne hrany nahor (päta steny).</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Low threshold for hysteresis (degrees; empty = half the threshold, 0 = off)</source>
      <translation>Nízka prahová hodnota pre hysteréziu (stupne; prázdne = polovica prahovej hodnoty, 0 = vypnuté)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Low threshold for hysteresis (degrees, 0 = off)</source>
      <translation>Dolná prahová hodnota pre hysteréziu (stupne, 0 = vypnuté)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Above 0, the edges above the threshold are kept together with the edges above this low threshold that connect to them through edges of the same convexity (hysteresis, as Canny's on images): a rim is followed through its weaker stretches, weak edges on their own stay out.</source>
      <translation>Pri hodnote nad 0 sa hrany nad prahovou hodnotou ponechajú spolu s hranami nad touto dolnou prahovou hodnotou, ktoré sa na ne napájajú cez hrany rovnakej konvexnosti (hysterézia ako v Cannyho detektore na obrazoch): okraj sa sleduje aj cez slabšie úseky, osamotené slabé hrany zostanú mimo.</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Stability check: runs with z shaken (0 = off)</source>
      <translation>Kontrola stability: behy s rozochveným z (0 = vypnuté)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>MeshLab removes edges in the order of their cost, and on flat ground a centimetre of noise in z changes that order, so a level of a few hundred faces can draw other edges from nearly the same data. The check decimates the levels after level 1 this many times more from it, each time with z moved at random by up to the noise below, and keeps at each of those levels only the edges that at least half of the runs draw too (by the persistence rule's match). Level 1 is not checked. Where level 1 has more than {:,} faces, the runs start from the first level that has no more, and check the levels after it, so that a run costs a fraction of the decimation. The log and the summary give how many edges each level left out. 0 keeps every edge of every level.</source>
      <translation>MeshLab odstraňuje hrany v poradí ich ceny a na rovnom teréne centimeter šumu v z toto poradie zmení, takže úroveň s niekoľkými stovkami trojuholníkov môže z takmer rovnakých dát nakresliť iné hrany. Kontrola decimuje úrovne po úrovni 1 toľkokrát navyše z nej, zakaždým so z náhodne posunutým najviac o šum nižšie, a na každej z týchto úrovní ponechá len hrany, ktoré nakreslí aj aspoň polovica behov (podľa zhody pravidla pretrvávania). Úroveň 1 sa nekontroluje. Ak má úroveň 1 viac ako {:,} trojuholníkov, behy začínajú od prvej úrovne, ktorá ich nemá viac, a kontrolujú úrovne po nej, takže beh stojí len zlomok decimácie. Záznam a súhrn uvádzajú, koľko hrán každá úroveň vynechala. 0 ponechá všetky hrany všetkých úrovní.</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Stability check: z noise (± map units)</source>
      <translation>Kontrola stability: šum v z (± mapové jednotky)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>How far the check moves each vertex of level 1 up or down, at most (uniformly). The default, 1 cm, lies well inside the noise of airborne LiDAR, so an edge that a move this small takes away is not structure of its level.</source>
      <translation>O koľko kontrola najviac posunie každý vrchol úrovne 1 nahor alebo nadol (rovnomerne). Predvolený 1 cm leží hlboko pod šumom leteckého LiDAR-u, takže hrana, ktorú taký malý posun odstráni, nie je štruktúrou svojej úrovne.</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Mesh CRS (override)</source>
      <translation>SRS siete (vynútiť)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>CRS of the points (override)</source>
      <translation>SRS bodov (vynútiť)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>The CRS of the point coordinates. Empty: the CRS the data carries, else the project CRS where it is projected; without either the run stops, since metres must not be labelled as degrees.</source>
      <translation>SRS súradníc bodov. Prázdne: SRS uložený v údajoch, inak SRS projektu, ak je projektovaný; bez nich sa beh zastaví, lebo metre sa nesmú označiť ako stupne.</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Maximum triangle edge length (0 = off)</source>
      <translation>Maximálna dĺžka hrany trojuholníka (0 = vypnuté)</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Remove triangles with an edge longer than this, measured in plan view (X, Y) so that steep walls stay: the long triangles across data gaps, as CloudCompare's maximum edge length or LAStools' concavity do. In map units; 0 keeps every triangle (the peel below handles the data's edge).</source>
      <translation>Odstráni trojuholníky s hranou dlhšou ako táto hodnota, meranou v pôdoryse (X, Y), aby strmé steny zostali: dlhé trojuholníky cez medzery v údajoch, ako to robí maximálna dĺžka hrany v CloudCompare alebo concavity v LAStools. V mapových jednotkách; 0 ponechá všetky trojuholníky (okraj údajov rieši odlúpenie nižšie).</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>Peel slivers off the data's edge</source>
      <translation>Odstrániť úzke trojuholníky na okraji údajov</translation>
    </message>
    <message>
      <location filename="../algorithms/parameters.py" />
      <source>A Delaunay TIN covers the convex hull of its points, so along the data's edge it spans slivers and long triangles whose steep, arbitrary angles show as false breaklines. On: a triangle on the edge is removed when the circle through its corners (in plan) has a radius over {:g} times the local point spacing (of the points at its corners, so that sparse ground beside dense ground stays), and so on inwards while the triangles behind it are as bad (an alpha shape from the data's own spacing). A data gap that touches the data's edge is removed; a gap inside the data stays spanned. The log says how many were removed. In a mesh made elsewhere, which may be decimated, only flat ones go (an angle over {:g}°).</source>
      <translation>Delaunayov TIN pokrýva konvexný obal svojich bodov, preto pozdĺž okraja údajov vytvára úzke a dlhé trojuholníky, ktorých strmé, náhodné uhly sa prejavia ako falošné lomové čiary. Zapnuté: trojuholník na okraji sa odstráni, keď kružnica cez jeho vrcholy (v pôdoryse) má polomer väčší ako {:g}-násobok miestnej vzdialenosti bodov (bodov v jeho vrcholoch, aby riedky terén vedľa hustého zostal), a tak ďalej dovnútra, kým sú trojuholníky za ním rovnako zlé (alfa tvar z vlastnej hustoty údajov). Medzera v údajoch, ktorá sa dotýka okraja údajov, sa odstráni; medzera vnútri údajov zostane pokrytá. Záznam uvedie, koľko sa ich odstránilo. V sieti vytvorenej inde, ktorá môže byť decimovaná, sa odstránia len ploché trojuholníky (uhol nad {:g}°).</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>{} is a file, not a folder: {}</source>
      <translation>{} je súbor, nie priečinok: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>{}: the file name {} is {} bytes long; a GeoPackage's may have {} at the most (SQLite adds '-journal' to it, within the {} bytes a file name may have).</source>
      <translation>{}: názov súboru {} má {} bajtov; názov GeoPackage môže mať najviac {} (SQLite k nemu pridáva „-journal“ v rámci {} bajtov, ktoré môže mať názov súboru).</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>{}: the folder {} cannot be created, {} is a file.</source>
      <translation>{}: priečinok {} nemožno vytvoriť, {} je súbor.</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>{}: the folder {} cannot be written.</source>
      <translation>{}: do priečinka {} nemožno zapisovať.</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>{} would overwrite the input {}: choose another file.</source>
      <translation>Výstup {} by prepísal vstup {}: zvoľte iný súbor.</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>{} and {} would both be written to {}: choose two different files.</source>
      <translation>Výstupy {} a {} by sa oba zapísali do {}: zvoľte dva rôzne súbory.</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>An output would overwrite the input {}.</source>
      <translation>Výstup by prepísal vstup {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>Could not write the table: {}</source>
      <translation>Tabuľku nemožno zapísať: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/run_outputs.py" />
      <source>Could not write {}: {}</source>
      <translation>Nepodarilo sa zapísať {}: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/sinks.py" />
      <source>Neither the data nor the project has a projected CRS: give the data's.</source>
      <translation>Údaje ani projekt nemajú projektovaný SRS: zadajte SRS údajov.</translation>
    </message>
    <message>
      <location filename="../algorithms/sinks.py" />
      <source>The results are in the mesh's CRS, {}: the project's is {}.</source>
      <translation>Výsledky sú v SRS siete, {}: SRS projektu je {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/sinks.py" />
      <source>geographic ({}), in degrees</source>
      <translation>geografický ({}), v stupňoch</translation>
    </message>
    <message>
      <location filename="../algorithms/sinks.py" />
      <source>not set</source>
      <translation>nenastavený</translation>
    </message>
    <message>
      <location filename="../algorithms/sinks.py" />
      <source>The mesh cannot be transformed from {} to {}: some coordinates fall outside the target CRS.</source>
      <translation>Sieť nemožno transformovať z {} do {}: niektoré súradnice ležia mimo cieľového SRS.</translation>
    </message>
    <message>
      <location filename="../algorithms/sinks.py" />
      <source>Could not write features: {}</source>
      <translation>Prvky sa nepodarilo zapísať: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/styles.py" />
      <source>Level {} ({:,} faces)</source>
      <translation>Úroveň {} ({:,} trojuholníkov)</translation>
    </message>
    <message>
      <location filename="../algorithms/styles.py" />
      <source>{} (TIN)</source>
      <translation>{} (TIN)</translation>
    </message>
    <message>
      <location filename="../algorithms/styles.py" />
      <source>level {}</source>
      <translation>úroveň {}</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>No tiles were given: a folder of LAS/LAZ tiles, a .vpc file, or files separated by ';'.</source>
      <translation>Neboli zadané žiadne dlaždice: priečinok s dlaždicami LAS/LAZ, súbor .vpc alebo súbory oddelené znakom ';'.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Tiled workflow over a region</source>
      <translation>Spracovanie oblasti po dlaždiciach</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Edge detection over many LAS/LAZ tiles (a national survey's 1 km² files) with one seamless result. Each tile is triangulated with a halo of its neighbours' points, optionally decimated into levels, its edges detected (and their persistence across the levels), and only the edges whose midpoint lies in the tile's own core are kept: an edge across a tile border is found, and kept exactly once.&lt;br&gt;&lt;br&gt;The tiles run in worker processes, as many at once as cores and memory allow, or on a Dask cluster given its scheduler address. Per-tile results and a manifest go into the output folder: run again with the same parameters and the tiles already done are skipped. A tile that fails is named with its error; the others go on, and the run then ends with an error listing the failed tiles, without merging.</source>
      <translation>Detekcia hrán na mnohých dlaždiciach LAS/LAZ (súbory 1 km² z celoštátneho leteckého laserového skenovania) s jedným bezšvovým výsledkom. Každá dlaždica sa strianguluje s presahom bodov susedných dlaždíc, voliteľne sa decimuje na úrovne, detegujú sa jej hrany (a ich perzistencia naprieč úrovňami) a ponechajú sa len hrany, ktorých stred leží vo vlastnom jadre dlaždice: hrana cez hranicu dlaždíc sa nájde a ponechá práve raz.&lt;br&gt;&lt;br&gt;Dlaždice sa spracúvajú v pomocných procesoch, súčasne toľko, koľko dovolia jadrá a pamäť, alebo na klastri Dask zadanom adresou jeho plánovača. Výsledky jednotlivých dlaždíc a manifest sa ukladajú do výstupného priečinka: pri opätovnom spustení s rovnakými parametrami sa už hotové dlaždice preskočia. Dlaždica, ktorá zlyhá, sa uvedie s chybou; ostatné pokračujú a beh potom skončí chybou so zoznamom zlyhaných dlaždíc, bez zlúčenia.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Tiles</source>
      <translation>Dlaždice</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>The LAS/LAZ/COPC tiles: point cloud layers, tile files or virtual point clouds (.vpc, as QGIS makes); the picker's Add Directory… adds a folder's tile and .vpc files (a tile given twice counts once). From qgis_process or a script also a folder, or paths separated by ';'. The layout comes from the file headers (bounds), not from the names.</source>
      <translation>Dlaždice LAS/LAZ/COPC: vrstvy mračien bodov, súbory dlaždíc alebo virtuálne mračná bodov (.vpc, aké vytvára QGIS); pridanie adresára vo výbere vstupov pridá súbory dlaždíc a .vpc z priečinka (dlaždica zadaná dvakrát sa počíta raz). Z qgis_process alebo zo skriptu aj priečinok alebo cesty oddelené znakom ';'. Rozloženie sa určí z hlavičiek súborov (rozsahy), nie z názvov.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Point classes</source>
      <translation>Triedy bodov</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>ASPRS classes of the points to triangulate, separated by commas (2 = ground).</source>
      <translation>Triedy ASPRS bodov, ktoré sa majú triangulovať, oddelené čiarkami (2 = terén).</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Halo width (m)</source>
      <translation>Šírka presahu (m)</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Each tile is triangulated with its neighbours' points up to this distance beyond its bounds, so that its triangles along the cuts are the region's own. 50 m is enough for IGN LiDAR HD ground points (the 2x2 test of a 1 km² sample gives the single run's edges exactly); raise it where gaps in the ground points (large buildings, water) are wider. The summary's unverified_faces counts the triangles over a core whose circumcircle reaches past the halo.</source>
      <translation>Každá dlaždica sa strianguluje s bodmi susedov do tejto vzdialenosti za jej hranicami, aby jej trojuholníky pozdĺž rezov boli tie isté ako v celej oblasti. Pre body terénu IGN LiDAR HD stačí 50 m (test 2x2 na vzorke 1 km² dáva presne hrany jedného behu); zväčšite ho tam, kde sú medzery v bodoch terénu (veľké budovy, voda) širšie. Hodnota unverified_faces v súhrne udáva počet trojuholníkov nad jadrom, ktorých opísaná kružnica siaha za presah.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Decimation levels after the TIN</source>
      <translation>Úrovne decimácie po TIN</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Empty: detection on each tile's TIN only. Otherwise QECD levels as in the decimation algorithm (for example '0.2, 0.2, 0.2, 0.2': each 20 % of the previous). Levels are numbered as in the paper's Tab. 3: the TIN is level 0 and each step makes the next level 1…n; the TIN's edges get their persistence across them (0 = no match at level 1).</source>
      <translation>Prázdne: detekcia len na TIN každej dlaždice. Inak úrovne QECD ako v algoritme decimácie (napríklad '0.2, 0.2, 0.2, 0.2': každá 20 % predchádzajúcej). Úrovne sú číslované ako v Tab. 3 článku: TIN je úroveň 0 a každý krok vytvorí ďalšiu úroveň 1…n; hrany TIN dostanú svoju perzistenciu naprieč nimi (0 = žiadna zhoda na úrovni 1).</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Edges whose dihedral angle is larger than this are selected, at every level.</source>
      <translation>Vyberú sa hrany, ktorých uhol medzi normálami je väčší ako táto hodnota, na každej úrovni.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Persistence tolerance (m)</source>
      <translation>Tolerancia perzistencie (m)</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>How near (in plan) a coarser level's edge must be to count as the same edge; 0 = half the expected edge length of each level, as in the edge hierarchy algorithm.</source>
      <translation>Ako blízko (v pôdoryse) musí byť hrana hrubšej úrovne, aby sa považovala za tú istú hranu; 0 = polovica očakávanej dĺžky hrany každej úrovne, ako v algoritme hierarchie hrán.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Local worker processes</source>
      <translation>Lokálne pomocné procesy</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>How many tiles run at once on this machine; 0 = one per core, fewer when memory would not hold that many tiles.</source>
      <translation>Koľko dlaždíc sa na tomto počítači spracúva súčasne; 0 = jedna na jadro, menej, ak by sa toľko dlaždíc nezmestilo do pamäte.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Dask scheduler address</source>
      <translation>Adresa plánovača Dask</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Empty: local worker processes. Otherwise a dask.distributed scheduler such as tcp://host:8786; its workers need the plugin folder, the tiles and the output folder at the same paths as here (a shared file system), and the plugin's libraries (see the README).</source>
      <translation>Prázdne: lokálne pomocné procesy. Inak plánovač dask.distributed, napríklad tcp://host:8786; jeho pracovné procesy potrebujú priečinok zásuvného modulu, dlaždice a výstupný priečinok na rovnakých cestách ako tu (zdieľaný súborový systém) a knižnice zásuvného modulu (pozri README).</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Folder for the per-tile results</source>
      <translation>Priečinok pre výsledky jednotlivých dlaždíc</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>One .npz per tile and the manifest.json that lets a rerun skip the tiles already done.</source>
      <translation>Jeden súbor .npz na dlaždicu a manifest.json, vďaka ktorému opätovný beh preskočí už hotové dlaždice.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Write per-tile level meshes</source>
      <translation>Zapísať siete úrovní jednotlivých dlaždíc</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Also write each tile's TIN and levels (its core's faces) as PLY files into a 'meshes' folder inside the results folder.</source>
      <translation>Zapíše aj TIN a úrovne každej dlaždice (trojuholníky jej jadra) ako súbory PLY do priečinka 'meshes' vo výstupnom priečinku výsledkov.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Edges of the region</source>
      <translation>Hrany oblasti</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>3D lines: the fields of the edge detection and edge hierarchy algorithms plus the tile that holds each edge's midpoint. face_a and face_b number the faces of that tile's TIN or level.</source>
      <translation>3D línie: polia algoritmov detekcie hrán a hierarchie hrán a navyše dlaždica, v ktorej leží stred každej hrany. face_a a face_b sú čísla trojuholníkov v TIN alebo úrovni tejto dlaždice.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Summary per tile</source>
      <translation>Súhrn podľa dlaždíc</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>One row per tile: points, halo points, TIN size, edges, time.</source>
      <translation>Jeden riadok na dlaždicu: body, body z presahu, veľkosť TIN, hrany, čas.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>The Dask scheduler address must look like tcp://host:8786, not '{}'.</source>
      <translation>Adresa plánovača Dask musí mať tvar tcp://host:8786, nie '{}'.</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Point classes must be whole numbers separated by commas, not '{}'</source>
      <translation>Triedy bodov musia byť celé čísla oddelené čiarkami, nie '{}'</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Point classes must be codes from 0 to 255, not '{}'</source>
      <translation>Triedy bodov musia byť kódy od 0 do 255, nie '{}'</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>{} tiles, {:,} points in their headers</source>
      <translation>Počet dlaždíc: {}, bodov v ich hlavičkách: {:,}</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>On the Dask cluster at {} ({} workers)</source>
      <translation>Na klastri Dask na adrese {} (pracovné procesy: {})</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>On {} local worker processes</source>
      <translation>Počet lokálnych pomocných procesov: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Tile {} failed: {}</source>
      <translation>Dlaždica {} zlyhala: {}</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Tile {}{}: {:,} points + {:,} from the halo; TIN {:,} faces; edges per level {}; {} unverified faces over the core; {:.1f} s</source>
      <translation>Dlaždica {}{}: {:,} bodov + {:,} z presahu; TIN {:,} trojuholníkov; hrany podľa úrovní {}; {} neoverených trojuholníkov nad jadrom; {:.1f} s</translation>
    </message>
    <message>
      <location filename="../algorithms/tiled_workflow.py" />
      <source> (done before)</source>
      <translation> (hotová už predtým)</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Triangulate ground points (2.5D Delaunay TIN)</source>
      <translation>Triangulácia bodov terénu (2.5D Delaunayova TIN)</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Builds a 2.5D Delaunay triangulation (TIN) of terrain points, the first step of 'Edge detection using triangular network decimation': from a LiDAR point cloud (LAS, LAZ or COPC) only the points of the chosen classes are used, by default ASPRS class 2 (ground). A vector point layer (Z from the geometry or a field) or a DEM raster band (one vertex per cell centre, no-data cells skipped) can be triangulated instead; give exactly one of the three inputs.&lt;br&gt;&lt;br&gt;Points with the same X and Y are merged into one vertex (keeping the lowest, the highest or the first). The slivers and long triangles that a Delaunay triangulation spans along the data's outer edge are peeled off by a rule taken from the data's own point spacing; an optional maximum edge length also removes long triangles across data gaps. Coordinates stay in double precision.&lt;br&gt;&lt;br&gt;The result is a binary PLY mesh, loaded as a mesh layer with the input's CRS (also written in the PLY header; for data without one, the CRS given, else the projected project CRS, else the run stops), ready for the decimation and edge detection algorithms. The triangulation uses startinpy. From 250,000 points on it runs on two cores: a second Python process (the one the decimation uses) triangulates the western part while QGIS triangulates the rest, and the halves are merged along the seam and checked; should that fail, one process does it all and the log says why.</source>
      <translation>Vytvorí 2.5D Delaunayovu trianguláciu (TIN) bodov terénu, prvý krok článku „Detekcia hrán pomocou zjednodušenia trojuholníkovej siete“: z mračna bodov LiDAR (LAS, LAZ alebo COPC) sa použijú len body zvolených tried, predvolene trieda ASPRS 2 (terén). Namiesto toho možno triangulovať vektorovú bodovú vrstvu (Z z geometrie alebo z poľa) alebo pásmo rastra DMR (jeden vrchol na stred bunky, bunky bez údajov sa preskočia); zadajte práve jeden z troch vstupov.&lt;br&gt;&lt;br&gt;Body s rovnakými X a Y sa zlúčia do jedného vrcholu (ponechá sa najnižší, najvyšší alebo prvý). Úzke a dlhé trojuholníky, ktoré Delaunayova triangulácia vytvorí pozdĺž vonkajšieho okraja údajov, sa odstránia podľa pravidla odvodeného z vlastnej hustoty bodov; voliteľná maximálna dĺžka hrany odstráni aj dlhé trojuholníky cez medzery v údajoch. Súradnice zostávajú v dvojitej presnosti.&lt;br&gt;&lt;br&gt;Výsledkom je binárna sieť PLY, načítaná ako vrstva siete so SRS vstupu (zapísaným aj v hlavičke PLY; pre údaje bez SRS zadaný SRS, inak projektovaný SRS projektu, inak sa beh zastaví), pripravená pre algoritmy decimácie a detekcie hrán. Trianguláciu vykonáva startinpy. Od 250 000 bodov pracuje na dvoch jadrách: druhý proces Pythonu (ten, ktorý používa decimácia) trianguluje západnú časť, kým QGIS trianguluje zvyšok, a obe polovice sa zlúčia pozdĺž švu a overia; ak to zlyhá, všetko spraví jeden proces a záznam uvedie prečo.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Input, one of three: point cloud (LAS, LAZ or COPC)</source>
      <translation>Vstup, jeden z troch: mračno bodov (LAS, LAZ alebo COPC)</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A point cloud layer backed by a LAS, LAZ or COPC file, or the path of a LAS/LAZ file. It is read in chunks, so files of tens of millions of points fit in memory.</source>
      <translation>Vrstva mračna bodov založená na súbore LAS, LAZ alebo COPC, alebo cesta k súboru LAS/LAZ. Číta sa po častiach, takže do pamäte sa zmestia aj súbory s desiatkami miliónov bodov.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Input, one of three: vector points</source>
      <translation>Vstup, jeden z troch: vektorové body</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A point layer; each point (or part of a multipoint) becomes a vertex.</source>
      <translation>Bodová vrstva; každý bod (alebo časť multibodu) sa stane vrcholom.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Height field of the vector points</source>
      <translation>Pole výšky vektorových bodov</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The field holding each point's height. Empty: the Z of the geometry. Points with no height are skipped.</source>
      <translation>Pole s výškou každého bodu. Prázdne: Z z geometrie. Body bez výšky sa preskočia.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Input, one of three: DEM raster</source>
      <translation>Vstup, jeden z troch: raster DMR</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A terrain raster such as a national DTM; every cell centre with a value becomes a vertex.</source>
      <translation>Terénny raster, napríklad národný DMR; každý stred bunky s hodnotou sa stane vrcholom.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>DEM band</source>
      <translation>Pásmo DMR</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The band holding the heights.</source>
      <translation>Pásmo s výškami.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Point classes to keep</source>
      <translation>Ponechané triedy bodov</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>ASPRS classification codes of the point cloud points to triangulate; 2 is ground. Not used for vector or raster inputs.</source>
      <translation>Klasifikačné kódy ASPRS bodov mračna, ktoré sa majú triangulovať; 2 je terén. Pri vektorových alebo rastrových vstupoch sa nepoužíva.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Clip to extent</source>
      <translation>Orezať na rozsah</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Only points inside this rectangle are used (the paper cut 1 × 1 km study areas).</source>
      <translation>Použijú sa len body vnútri tohto obdĺžnika (článok vyrezal študijné územia 1 × 1 km).</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Points with the same X and Y</source>
      <translation>Body s rovnakými X a Y</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Keep the lowest</source>
      <translation>Ponechať najnižší</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Keep the highest</source>
      <translation>Ponechať najvyšší</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Keep the first</source>
      <translation>Ponechať prvý</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>A TIN has one height per position: of the points sharing X and Y, keep the lowest, the highest or the first in input order. The log reports how many were merged.</source>
      <translation>TIN má na každej polohe jednu výšku: z bodov so spoločnými X a Y sa ponechá najnižší, najvyšší alebo prvý v poradí vstupu. Protokol uvádza, koľko bodov sa zlúčilo.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>TIN mesh</source>
      <translation>Sieť TIN</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>PLY mesh (*.ply)</source>
      <translation>Sieť PLY (*.ply)</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The TIN as a binary PLY file with double-precision vertices and the CRS in its header.</source>
      <translation>TIN ako binárny súbor PLY s vrcholmi v dvojitej presnosti a SRS v hlavičke.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Points read</source>
      <translation>Načítané body</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Points kept (classes and extent)</source>
      <translation>Ponechané body (triedy a rozsah)</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Duplicate XY points merged</source>
      <translation>Zlúčené duplicitné body XY</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Faces removed by the maximum edge length</source>
      <translation>Trojuholníky odstránené maximálnou dĺžkou hrany</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Slivers and long triangles peeled from the hull</source>
      <translation>Úzke a dlhé trojuholníky odstránené z obalu</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Vertices</source>
      <translation>Vrcholy</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <location filename="../core/report.py" />
      <source>Faces</source>
      <translation>Trojuholníky</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Give exactly one input: a point cloud, a vector point layer or a DEM raster.</source>
      <translation>Zadajte práve jeden vstup: mračno bodov, vektorovú bodovú vrstvu alebo raster DMR.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>{:,} points read, {:,} kept</source>
      <translation>{:,} načítaných bodov, {:,} ponechaných</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The point cloud must be a LAS, LAZ or COPC file; {} is not one.</source>
      <translation>Mračno bodov musí byť súbor LAS, LAZ alebo COPC; {} ním nie je.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The point layer has no Z values: choose the field that holds the heights.</source>
      <translation>Bodová vrstva nemá hodnoty Z: zvoľte pole, ktoré obsahuje výšky.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>No point with a height was found in the vector layer{}.</source>
      <translation>Vo vektorovej vrstve{} sa nenašiel žiadny bod s výškou.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source> inside the extent</source>
      <translation> vnútri rozsahu</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The DEM has no band {}.</source>
      <translation>DMR nemá pásmo {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>The extent misses the cells of the DEM {}.</source>
      <translation>Rozsah sa neprekrýva s bunkami DMR {}.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>Band {} of {} does not hold numbers.</source>
      <translation>Pásmo {} rastra {} neobsahuje čísla.</translation>
    </message>
    <message>
      <location filename="../algorithms/triangulate_ground.py" />
      <source>All {:,} cells of band {} of {} are no-data{}: there is nothing to triangulate.</source>
      <translation>Všetkých {:,} buniek pásma {} rastra {} je bez údajov{}: nie je čo triangulovať.</translation>
    </message>
    <message>
      <location filename="../core/cleaning.py" />
      <source>The file's {:,} faces with fewer than three corners were dropped</source>
      <translation>Zo súboru sa vypustilo {:,} trojuholníkov s menej ako tromi vrcholmi</translation>
    </message>
    <message>
      <location filename="../core/cleaning.py" />
      <source>Mesh before cleaning: {:,} vertices, {:,} faces</source>
      <translation>Sieť pred čistením: {:,} vrcholov, {:,} trojuholníkov</translation>
    </message>
    <message>
      <location filename="../core/cleaning.py" />
      <source>Merged {:,} duplicate vertices, dropped {:,} degenerate (zero-area) faces, {:,} duplicate faces and {:,} unreferenced vertices</source>
      <translation>Zlúčených duplicitných vrcholov: {:,}; vypustených degenerovaných trojuholníkov (s nulovou plochou): {:,}, duplicitných trojuholníkov: {:,} a nepoužitých vrcholov: {:,}</translation>
    </message>
    <message>
      <location filename="../core/cleaning.py" />
      <source>Mesh after cleaning: {:,} vertices, {:,} faces</source>
      <translation>Sieť po čistení: {:,} vrcholov, {:,} trojuholníkov</translation>
    </message>
    <message>
      <location filename="../core/cleaning.py" />
      <source>All {:,} faces are degenerate (zero area); nothing is left to measure</source>
      <translation>Všetky trojuholníky ({:,}) sú degenerované (s nulovou plochou); nezostalo nič na meranie</translation>
    </message>
    <message>
      <location filename="../core/cleaning.py" />
      <location filename="../core/hierarchy_run.py" />
      <source>{} ({:,} faces)</source>
      <translation>{} ({:,} trojuholníkov)</translation>
    </message>
    <message>
      <location filename="../core/dihedral.py" />
      <location filename="../core/strip.py" />
      <source>The threshold angle must lie between 0 and 180 degrees, not {}</source>
      <translation>Prahová hodnota uhla musí byť medzi 0 a 180 stupňami, nie {}</translation>
    </message>
    <message>
      <location filename="../core/dihedral.py" />
      <source>Unknown edge type '{}': use one of {}</source>
      <translation>Neznámy typ hrán '{}': použite jeden z typov {}</translation>
    </message>
    <message>
      <location filename="../core/evaluate.py" />
      <source>A buffer of {:g} cuts the {:,.0f} map units of lines into {:,} pieces, more than the {:,} it can measure: give a buffer of at least {:.3g}</source>
      <translation>Buffer {:g} rozdelí {:,.0f} mapových jednotiek línií na {:,} kúskov, viac ako {:,}, ktoré dokáže zmerať: zadajte buffer aspoň {:.3g}</translation>
    </message>
    <message>
      <location filename="../core/evaluate.py" />
      <source>The buffer must be positive, not {}</source>
      <translation>Obalová zóna musí byť kladná, nie {}</translation>
    </message>
    <message>
      <location filename="../core/files.py" />
      <source>a folder</source>
      <translation>priečinok</translation>
    </message>
    <message>
      <location filename="../core/files.py" />
      <source>not a regular file (a FIFO, device or socket)</source>
      <translation>nie je bežný súbor (je to FIFO, zariadenie alebo soket)</translation>
    </message>
    <message>
      <location filename="../core/files.py" />
      <source>{} is {}: an output file cannot replace it</source>
      <translation>{} je {}: výstupný súbor ho nemôže nahradiť</translation>
    </message>
    <message>
      <location filename="../core/hierarchy.py" />
      <source>level {}: {:.1f} % of detected edges persist, {:.2f} % expected by chance; detected ÷ uniform chance {:.1f}, ÷ random level-1 TIN edges {:.1f}, ÷ level-1 edges bent between half the threshold and the threshold {:.1f}</source>
      <translation>úroveň {}: pretrvá {:.1f} % detegovaných hrán, náhodou by sa očakávalo {:.2f} %; detegované ÷ rovnomerná náhoda {:.1f}, ÷ náhodné hrany TIN úrovne 1 {:.1f}, ÷ hrany úrovne 1 zalomené medzi polovicou prahovej hodnoty a prahovou hodnotou {:.1f}</translation>
    </message>
    <message>
      <location filename="../core/hierarchy_run.py" />
      <source>level {}: match tolerance {:.2f} (map units)</source>
      <translation>úroveň {}: tolerancia zhody {:.2f} (mapové jednotky)</translation>
    </message>
    <message>
      <location filename="../core/hierarchy_run.py" />
      <source>level {}: {:,} of {:,} selected edges left out as unstable: fewer than half of the stability check's runs (z shaken a little) draw them</source>
      <translation>úroveň {}: {:,} z {:,} vybraných hrán vynechaných ako nestabilné: kreslí ich menej ako polovica behov kontroly stability (s mierne rozochveným z)</translation>
    </message>
    <message>
      <location filename="../core/hierarchy_run.py" />
      <source>{:,} of {:,} level-1 edges persist to level {}</source>
      <translation>{:,} z {:,} hrán úrovne 1 pretrvá po úroveň {}</translation>
    </message>
    <message>
      <location filename="../core/hierarchy_run.py" />
      <source>Level {} is too coarse: no two of its faces share an edge, so it has no angles to measure. The level sequence goes too far for this TIN: end it earlier, or give larger steps; a level should keep at least a few hundred faces.</source>
      <translation>Úroveň {} je príliš hrubá: žiadne dva jej trojuholníky nezdieľajú hranu, takže nemá uhly na meranie. Postupnosť úrovní ide pre tento TIN príliš ďaleko: ukončite ju skôr alebo zadajte väčšie kroky; úroveň by mala ponechať aspoň niekoľko stoviek trojuholníkov.</translation>
    </message>
    <message>
      <location filename="../core/hierarchy_run.py" />
      <source>Measuring level {}, cleaned as its file is read (not peeled again):</source>
      <translation>Meranie úrovne {}, vyčistenej tak ako pri načítaní jej súboru (úzke trojuholníky na okraji sa už znova neodstraňujú):</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>The bin width must be a positive number of degrees, not {:g}</source>
      <translation>Šírka triedy histogramu musí byť kladný počet stupňov, nie {:g}</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>The bin width must be at most 90 degrees (two bins), not {:g}</source>
      <translation>Šírka triedy histogramu môže byť najviac 90 stupňov (dve triedy), nie {:g}</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>The threshold angle must lie between 0 and 180 degrees, not {:g}</source>
      <translation>Prahová hodnota uhla musí byť medzi 0 a 180 stupňami, nie {:g}</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>The MAD factor k must be positive, not {:g}</source>
      <translation>Násobok MAD k musí byť kladný, nie {:g}</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>The top-p percentage must lie between 0 and 100 (exclusive), not {:g}</source>
      <translation>Percento p najstrmších hrán musí ležať medzi 0 a 100 (okrem nich), nie {:g}</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>The mesh has no interior edges (no two faces share an edge); there are no angles to count</source>
      <translation>Sieť nemá žiadne vnútorné hrany (žiadne dva trojuholníky nezdieľajú hranu); nie sú žiadne uhly na spočítanie</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Dihedral angles must be finite and lie between 0 and 180 degrees</source>
      <translation>Uhly normál musia byť konečné a ležať medzi 0 a 180 stupňami</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Rosin (unimodal)</source>
      <translation>Rosin (unimodálny)</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Rosin's unimodal method (Rosin 2001), the noise floor: a straight line from the histogram's peak to its last non-empty bin; the bin lying furthest below that line is the corner where the mass of near-coplanar edges (smooth ground and noise) gives way to the tail. Edges below it are noise; above it lie breaklines and the rougher ground alike (15° on the quarry sample, against the paper's 35°), so it is a floor for the threshold rather than one. No parameter.</source>
      <translation>Rosinova unimodálna metóda (Rosin 2001), hladina šumu: priamka od maxima histogramu po jeho posledný neprázdny interval; interval, ktorý leží najďalej pod touto priamkou, je koleno, kde masa takmer koplanárnych hrán (hladký terén a šum) prechádza do chvosta. Hrany pod ním sú šum; nad ním ležia lomové čiary aj drsnejší terén (15° na vzorke lomu oproti 35° v článku), preto je to spodná hranica prahovej hodnoty, nie prahová hodnota. Bez parametra.</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Otsu</source>
      <translation>Otsu</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Otsu's method (Otsu 1979): the bin end that splits the angles into the two classes with the largest between-class variance. It assumes two populations; a terrain histogram usually has one peak and a tail, so it may land anywhere in the tail.</source>
      <translation>Otsuova metóda (Otsu 1979): koniec intervalu, ktorý rozdelí uhly do dvoch tried s najväčším medzitriednym rozptylom. Predpokladá dve populácie; histogram terénu má zvyčajne jedno maximum a chvost, takže prahová hodnota môže padnúť kamkoľvek do chvosta.</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Median + k·1.4826·MAD</source>
      <translation>Medián + k·1,4826·MAD</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>median + {k}·1.4826·MAD</source>
      <translation>medián + {k}·1,4826·MAD</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Median + k·1.4826·MAD: k robust standard deviations above the median angle (MAD = median absolute deviation from the median; 1.4826·MAD estimates the standard deviation of normal noise). It treats the near-flat edges as Gaussian noise and needs k (default 3).</source>
      <translation>Medián + k·1,4826·MAD: k robustných smerodajných odchýlok nad mediánom uhlov (MAD = medián absolútnych odchýlok od mediánu; 1,4826·MAD odhaduje smerodajnú odchýlku normálneho šumu). Takmer rovinné hrany považuje za gaussovský šum a potrebuje k (predvolene 3).</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Top p %</source>
      <translation>Horných p %</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>top {p} %</source>
      <translation>najstrmších {p} %</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Top p %: the angle that the steepest p % of the edges exceed (default 5 %, about the share the paper's thresholds kept: 3.85 % above 30° in Rača, 6.4 % above 35° in the quarry). It fixes the share of edges in advance instead of reading a break from the data.</source>
      <translation>Horných p %: uhol, ktorý prekračuje najstrmších p % hrán (predvolene 5 %, približne podiel, ktorý ponechali prahové hodnoty v článku: 3.85 % nad 30° v Rači, 6.4 % nad 35° v lome). Podiel hrán určuje vopred namiesto toho, aby lom terénu odčítal z dát.</translation>
    </message>
    <message>
      <location filename="../core/histogram.py" />
      <source>Unknown suggestion method '{}': use one of {}</source>
      <translation>Neznáma metóda návrhu '{}': použite jednu z metód {}</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>MeshLab's single pass ({:,} faces)</source>
      <translation>Jeden prechod MeshLabu ({:,} trojuholníkov)</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>Target face counts: {}</source>
      <translation>Cieľové počty trojuholníkov: {}</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>Decimating in a single pass: {}</source>
      <translation>Decimácia jedným prechodom: {}</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>Decimating in patches: {}</source>
      <translation>Decimácia po častiach: {}</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>Decimating with pymeshlab in {}</source>
      <translation>Decimácia pomocou pymeshlab v {}</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>Level {} ({}): {:,} faces, {:,} vertices; {:,} faces removed after MeshLab (back-to-back flaps, duplicates), {:,} folded faces (facing down)</source>
      <translation>Úroveň {} ({}): {:,} trojuholníkov, {:,} vrcholov; {:,} trojuholníkov odstránených po spracovaní v MeshLab (dvojice priliehajúce rubom k sebe, duplicity), {:,} preložených trojuholníkov (otočených lícom nadol)</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>Level {} asks for {:,} faces, but the mesh it starts from has {:,}: it is left as it is.</source>
      <translation>Úroveň {} požaduje {:,} trojuholníkov, ale sieť, z ktorej vychádza, ich má {:,}: ponechá sa bez zmeny.</translation>
    </message>
    <message>
      <location filename="../core/level_decimation.py" />
      <source>Level {} stopped at {:,} faces, above its target of {:,}: no edge is left that may collapse (the preserved boundary or topology keeps the rest; with Preserve boundary on, a level keeps at least the outline's vertices).</source>
      <translation>Úroveň {} sa zastavila na {:,} trojuholníkoch, nad svojím cieľom {:,}: nezostala žiadna hrana, ktorú by bolo možné zlúčiť (zvyšok drží zachovaný okraj alebo topológia; pri zapnutom zachovaní okraja si úroveň ponechá aspoň vrcholy obrysu).</translation>
    </message>
    <message>
      <location filename="../core/levels.py" />
      <source>The level sequence is empty: give target face counts and/or shares of the previous level, such as '1000000, 0.2, 0.2'</source>
      <translation>Postupnosť úrovní je prázdna: zadajte cieľové počty trojuholníkov a/alebo podiely predchádzajúcej úrovne, napríklad '1000000, 0.2, 0.2'</translation>
    </message>
    <message>
      <location filename="../core/levels.py" />
      <source>Level {} ('{}') is not a number</source>
      <translation>Úroveň {} ('{}') nie je číslo</translation>
    </message>
    <message>
      <location filename="../core/levels.py" />
      <source>Level {} ('{}'): a percentage must lie between 0 and 100</source>
      <translation>Úroveň {} ('{}'): percento musí byť medzi 0 a 100</translation>
    </message>
    <message>
      <location filename="../core/levels.py" />
      <source>Level {} ('{}') must be a face count of 1 or more or a share between 0 and 1</source>
      <translation>Úroveň {} ('{}') musí byť počet trojuholníkov 1 alebo viac, alebo podiel medzi 0 a 1</translation>
    </message>
    <message>
      <location filename="../core/levels.py" />
      <source>Level {} ('{}') is neither a face count (a whole number of 1 or more) nor a share of the previous level (a number below 1)</source>
      <translation>Úroveň {} ('{}') nie je ani počet trojuholníkov (celé číslo 1 alebo viac), ani podiel predchádzajúcej úrovne (číslo menšie ako 1)</translation>
    </message>
    <message>
      <location filename="../core/levels.py" />
      <source>Level {} ('{}') asks for more faces than MeshLab can count: a face count is at most {:,}</source>
      <translation>Úroveň {} ('{}') požaduje viac trojuholníkov, než dokáže MeshLab spočítať: počet trojuholníkov môže byť najviac {:,}</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{:,} bytes</source>
      <translation>{:,} bajtov</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{:,} bytes ({:,.1f} MiB)</source>
      <translation>{:,} bajtov ({:,.1f} MiB)</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{} is corrupt: its header gives {} as the number of {}, which is not a count</source>
      <translation>{0} je poškodený: jeho hlavička uvádza ako počet {2} hodnotu {1}, ktorá nie je počtom</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{} is corrupt: its header has no end_header line in its first {:,} bytes</source>
      <translation>{} je poškodený: jeho hlavička nemá v prvých {:,} bajtoch riadok end_header</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{} is corrupt: its header has no format line (format ascii 1.0 or binary)</source>
      <translation>{} je poškodený: jeho hlavička nemá riadok format (format ascii 1.0 alebo binary)</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{} is corrupt: its header line '{}' is not 'element &lt;name&gt; &lt;count&gt;'</source>
      <translation>{} je poškodený: riadok hlavičky '{}' nie je v tvare 'element &lt;name&gt; &lt;count&gt;'</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{} is corrupt: its header line '{}' is not a property PLY knows</source>
      <translation>{} je poškodený: riadok hlavičky '{}' nie je vlastnosť, ktorú PLY pozná</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{} is corrupt: its vertices have no x, y and z (their properties: {})</source>
      <translation>{} je poškodený: jeho vrcholy nemajú x, y a z (ich vlastnosti: {})</translation>
    </message>
    <message>
      <location filename="../core/mesh_header.py" />
      <source>{} is corrupt: its header announces {:,} vertices and {:,} faces, which take at least {}, but the file holds {} after its header</source>
      <translation>{} je poškodený: jeho hlavička ohlasuje {:,} vrcholov a {:,} trojuholníkov, ktoré zaberajú aspoň {}, ale súbor obsahuje za hlavičkou len {}</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>{} is a folder, not a mesh file</source>
      <translation>{} je priečinok, nie súbor siete</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>Unsupported mesh format '{}': use one of {}</source>
      <translation>Nepodporovaný formát siete '{}': použite jeden z formátov {}</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>a point cloud</source>
      <translation>mračno bodov</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>empty, or not a mesh</source>
      <translation>prázdny alebo nejde o sieť</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>{} has no faces (it is {}); a triangle mesh (TIN) is needed</source>
      <translation>{} nemá žiadne trojuholníky ({}); je potrebná trojuholníková sieť (TIN)</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>{} is corrupt: faces refer to vertex {:,}; vertex numbers cannot be negative</source>
      <translation>{} je poškodený: trojuholníky odkazujú na vrchol {:,}; čísla vrcholov nemôžu byť záporné</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>{} is corrupt: faces refer to vertex {:,} (counting from 0), past the {:,} it holds</source>
      <translation>{} je poškodený: trojuholníky odkazujú na vrchol {:,} (počítané od 0), za {:,} vrcholmi, ktoré obsahuje</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>{} has {:,} vertices with NaN or infinite coordinates</source>
      <translation>{} má {:,} vrcholov so súradnicami NaN alebo nekonečnými</translation>
    </message>
    <message>
      <location filename="../core/mesh_io.py" />
      <source>{} has coordinates up to {:.3g}: beyond ±{:.0e} the face areas overflow double precision. Are the units right? Scale the mesh first.</source>
      <translation>{} má súradnice až do {:.3g}: za hranicou ±{:.0e} plochy trojuholníkov pretečú dvojitú presnosť. Sú jednotky správne? Najprv sieť preškálujte.</translation>
    </message>
    <message>
      <location filename="../core/mesh_records.py" />
      <source>{} is corrupt: line {:,} has a face with vertex number 0, but OBJ numbers vertices from 1 (the file was probably written counting from 0)</source>
      <translation>{} je poškodený: riadok {:,} obsahuje trojuholník s vrcholom číslo 0, ale OBJ čísluje vrcholy od 1 (súbor bol pravdepodobne zapísaný s číslovaním od 0)</translation>
    </message>
    <message>
      <location filename="../core/mesh_records.py" />
      <source>{} is corrupt: it ends after {:,} of the {:,} faces its header announces</source>
      <translation>{} je poškodený: končí po {:,} z {:,} trojuholníkov, ktoré ohlasuje jeho hlavička</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>the single pass was asked for</source>
      <translation>bol požadovaný jeden prechod</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>The fast first reduction stops at {:g} times the first level's target, but that level keeps {:.0%} of the faces: choose In patches, Single pass or Automatic, or a smaller first level.</source>
      <translation>Rýchle prvé zjednodušenie sa zastaví na {:g}-násobku cieľa prvej úrovne, ale táto úroveň ponecháva {:.0%} trojuholníkov: zvoľte Po častiach, Jedným prechodom alebo Automaticky, alebo menšiu prvú úroveň.</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>patches were asked for</source>
      <translation>boli požadované časti</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>the whole mesh would need about {:.1f} GiB in MeshLab, but only {:.1f} GiB is available</source>
      <translation>celá sieť by v MeshLabe potrebovala asi {:.1f} GiB, ale k dispozícii je len {:.1f} GiB</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>from {:,} faces on, patches take a fraction of a single pass's time and memory (a single pass would need about {:.1f} GiB)</source>
      <translation>od {:,} trojuholníkov vyššie potrebujú časti len zlomok času a pamäte jedného prechodu (jeden prechod by potreboval asi {:.1f} GiB)</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>the whole mesh fits in memory</source>
      <translation>celá sieť sa zmestí do pamäte</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>{} patches ({:,} vertices on the cuts), {} at once</source>
      <translation>Počet častí: {} ({:,} vrcholov na rezoch), súčasne {}</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>Each patch first reduced by {} {} to {:.0%} of its faces (at least {:g} times its target), then by MeshLab's QECD to its share of {:,} faces</source>
      <translation>Každá časť sa najprv zmenší pomocou {} {} na {:.0%} svojich trojuholníkov (najmenej na {:g}-násobok svojho cieľa), potom pomocou QECD MeshLabu na svoj podiel z {:,} trojuholníkov</translation>
    </message>
    <message>
      <location filename="../core/patch_decimate.py" />
      <source>Patches decimated and joined into {:,} faces, then {:,} along the cuts, in {:.0f} s</source>
      <translation>Časti sa zdecimovali a spojili do {:,} trojuholníkov, potom pozdĺž rezov na {:,}, za {:.0f} s</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>never classified</source>
      <translation>nikdy neklasifikované</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>unclassified</source>
      <translation>neklasifikované</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>ground</source>
      <translation>terén</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>low vegetation</source>
      <translation>nízka vegetácia</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>medium vegetation</source>
      <translation>stredná vegetácia</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>high vegetation</source>
      <translation>vysoká vegetácia</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>building</source>
      <translation>budova</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>low point (noise)</source>
      <translation>nízky bod (šum)</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>model key / reserved</source>
      <translation>kľúčový bod modelu / rezervované</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>water</source>
      <translation>voda</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>rail</source>
      <translation>železnica</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>road surface</source>
      <translation>povrch cesty</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>overlap / reserved</source>
      <translation>prekryv / rezervované</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>wire guard</source>
      <translation>ochranné lano</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>wire conductor</source>
      <translation>vodič vedenia</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>transmission tower</source>
      <translation>stožiar vedenia</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>wire connector</source>
      <translation>spojka vedenia</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>bridge deck</source>
      <translation>mostovka</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>high noise</source>
      <translation>vysoký šum</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>The file's header announces {0:,} points, but the file holds {1:,}: all {1:,} were read</source>
      <translation>Hlavička súboru ohlasuje {0:,} bodov, ale súbor obsahuje {1:,}: načítali sa všetky ({1:,})</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>{} is not a LAS or LAZ file (.las, .laz, .copc.laz)</source>
      <translation>{} nie je súbor LAS ani LAZ (.las, .laz, .copc.laz)</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>Cannot read {}: it is not a valid LAS/LAZ file ({})</source>
      <translation>{} sa nedá načítať: nie je to platný súbor LAS/LAZ ({})</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>The extent ({:.2f}, {:.2f}) – ({:.2f}, {:.2f}) misses the data of {}, which covers ({:.2f}, {:.2f}) – ({:.2f}, {:.2f})</source>
      <translation>Rozsah ({:.2f}; {:.2f}) – ({:.2f}; {:.2f}) míňa údaje súboru {}, ktoré pokrývajú ({:.2f}; {:.2f}) – ({:.2f}; {:.2f})</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>{} is corrupt or truncated: reading failed after {:,} of {:,} points ({})</source>
      <translation>{} je poškodený alebo neúplný: čítanie zlyhalo po {:,} z {:,} bodov ({})</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>no points at all</source>
      <translation>žiadne body</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>{} has no point of class {}. It holds {}</source>
      <translation>{} nemá žiadny bod triedy {}. Obsahuje: {}</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>{} is truncated or its header is wrong: the header announces {:,} points</source>
      <translation>{} je neúplný alebo má chybnú hlavičku: hlavička ohlasuje {:,} bodov</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>{} of {} bytes, but the file holds {:,} ({:,} bytes)</source>
      <translation>{} po {} bajtoch, ale súbor ich obsahuje {:,} ({:,} bajtov)</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>{}, but a LAZ file of {:,} bytes holds {:,} at the most</source>
      <translation>{}, ale súbor LAZ s veľkosťou {:,} bajtov ich obsahuje najviac {:,}</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>Point classes must be codes from 0 to 255, not {}</source>
      <translation>Triedy bodov musia byť kódy od 0 do 255, nie {}</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>Triangulating {} ({:,} points)</source>
      <translation>Triangulácia {} ({:,} bodov)</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>{} is truncated: it holds {:,} of the {:,} points its header announces</source>
      <translation>{} je neúplný: obsahuje {:,} z {:,} bodov, ktoré ohlasuje jeho hlavička</translation>
    </message>
    <message>
      <location filename="../core/pointcloud.py" />
      <source>None of the {:,} points of class {} in {} lies inside the extent</source>
      <translation>Žiadny z {:,} bodov triedy {} v {} neleží vnútri rozsahu</translation>
    </message>
    <message>
      <location filename="../core/region/cluster.py" />
      <source>Running on a Dask cluster needs the Python package 'distributed' ({}); install it as the plugin's other libraries, or leave the scheduler empty</source>
      <translation>Beh na klastri Dask vyžaduje balík Pythonu 'distributed' ({}); nainštalujte ho rovnako ako ostatné knižnice zásuvného modulu, alebo nechajte plánovač prázdny</translation>
    </message>
    <message>
      <location filename="../core/region/cluster.py" />
      <source>{} is not a Dask scheduler address such as tcp://192.168.1.10:8786: {}</source>
      <translation>{} nie je adresa plánovača Dask, napríklad tcp://192.168.1.10:8786: {}</translation>
    </message>
    <message>
      <location filename="../core/region/cluster.py" />
      <source>No Dask scheduler answers at {}: {}</source>
      <translation>Na adrese {} neodpovedá žiadny plánovač Dask: {}</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>The folder {} holds no LAS or LAZ file</source>
      <translation>Priečinok {} neobsahuje žiadny súbor LAS ani LAZ</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>Tile not found: {}</source>
      <translation>Dlaždica sa nenašla: {}</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>Cannot read the header of {}: {}</source>
      <translation>Hlavičku súboru {} nemožno načítať: {}</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>The header of {} gives the bounds {}, which are not a box: the file is damaged, or was written without its bounds (rewrite it with its bounds, for example with PDAL)</source>
      <translation>Hlavička súboru {} udáva hranice {}, ktoré nie sú obdĺžnik: súbor je poškodený alebo bol zapísaný bez hraníc (prepíšte ho s hranicami, napríklad pomocou PDAL)</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>{} is not a virtual point cloud (a STAC JSON with features): {}</source>
      <translation>{} nie je virtuálne mračno bodov (STAC JSON s prvkami): {}</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>A feature of {} has no data asset: {}</source>
      <translation>Prvok v {} nemá dátový súbor (asset data): {}</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>No tile was given: a folder of LAS/LAZ tiles, a list of files or a .vpc</source>
      <translation>Nebola zadaná žiadna dlaždica: priečinok s dlaždicami LAS/LAZ, zoznam súborov alebo .vpc</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>Tile names must be unique; these appear more than once: {}</source>
      <translation>Názvy dlaždíc musia byť jedinečné; tieto sa vyskytujú viackrát: {}</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>Tiles {} and {} cover the same ground: a tiled run needs tiles that meet edge to edge (remove duplicates or buffered copies)</source>
      <translation>Dlaždice {} a {} pokrývajú to isté územie: spracovanie po dlaždiciach potrebuje dlaždice, ktoré na seba presne nadväzujú okrajmi (odstráňte duplikáty alebo kópie s presahom)</translation>
    </message>
    <message>
      <location filename="../core/region/layout.py" />
      <source>The tiles are not all in one CRS ({}): reproject them to one first</source>
      <translation>Dlaždice nie sú všetky v jednom SRS ({}): najprv ich transformujte do jedného</translation>
    </message>
    <message>
      <location filename="../core/region/run.py" />
      <source>{} of {} tiles failed; nothing was merged. {}</source>
      <translation>Zlyhalo {} z {} dlaždíc; nič sa nespojilo. {}</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Level {} — {}</source>
      <translation>Úroveň {} — {}</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>{} (default)</source>
      <translation>{} (predvolený)</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Threshold {:.4g}° ({:.2f} % above)</source>
      <translation>Prahová hodnota {:.4g}° ({:.2f} % nad ňou)</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>{}: {:,} interior edges, {:,} faces</source>
      <translation>{}: {:,} vnútorných hrán, {:,} trojuholníkov</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Relative frequency</source>
      <translation>Relatívna početnosť</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Dihedral angle (°)</source>
      <translation>Uhol medzi normálami (°)</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Relative frequency (%), {:g}° bins</source>
      <translation>Relatívna početnosť (%), intervaly {:g}°</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Cumulative (CDF)</source>
      <translation>Kumulatívna (CDF)</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Cumulative share of edges (%)</source>
      <translation>Kumulatívny podiel hrán (%)</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>{}: {:.1f}° ({:.1f} % above)</source>
      <translation>{}: {:.1f}° ({:.1f} % nad ňou)</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>{} ({:,} edges)</source>
      <translation>{} ({:,} hrán)</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Threshold {}</source>
      <translation>Prahová hodnota {}</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>All levels: cumulative distribution of the angles</source>
      <translation>Všetky úrovne: kumulatívna distribučná funkcia uhlov</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>The figure can be written as PNG or SVG, not '{}'</source>
      <translation>Obrázok sa dá zapísať ako PNG alebo SVG, nie '{}'</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Level</source>
      <translation>Úroveň</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Edges above</source>
      <translation>Hrany nad prahovou hodnotou</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>% above</source>
      <translation>% nad</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Mean</source>
      <translation>Priemer</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Median</source>
      <translation>Medián</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>P90</source>
      <translation>P90</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>P95</source>
      <translation>P95</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>P99</source>
      <translation>P99</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Mesh</source>
      <translation>Sieť</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>{}: relative frequency of the dihedral angles (bars) and their cumulative distribution (line). The black dashed line marks the threshold, {:.4g}°, which {:,} of {:,} interior edges exceed ({:.2f} %); the coloured lines mark the suggested thresholds.</source>
      <translation>{}: relatívna početnosť uhlov medzi normálami (stĺpce) a ich kumulatívna distribučná funkcia (čiara). Čierna prerušovaná čiara vyznačuje prahovú hodnotu {:.4g}°, ktorú prekračuje {:,} z {:,} vnútorných hrán ({:.2f} %); farebné čiary vyznačujú navrhnuté prahové hodnoty.</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>The bars merge the {:g}° bins into {:g}° ones; the tables count the {:g}° bins.</source>
      <translation>Stĺpce zlučujú intervaly {:g}° do intervalov {:g}°; tabuľky počítajú v intervaloch {:g}°.</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Dihedral angle histograms</source>
      <translation>Histogramy uhlov medzi normálami</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Edges per level</source>
      <translation>Hrany podľa úrovní</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Angle statistics and suggested thresholds</source>
      <translation>Štatistiky uhlov a navrhnuté prahové hodnoty</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Histograms</source>
      <translation>Histogramy</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>The cumulative distributions of all levels, with the threshold dashed black.</source>
      <translation>Kumulatívne distribučné funkcie všetkých úrovní s prahovou hodnotou ako čiernou prerušovanou čiarou.</translation>
    </message>
    <message>
      <location filename="../core/report.py" />
      <source>Threshold suggestions</source>
      <translation>Návrhy prahovej hodnoty</translation>
    </message>
    <message>
      <location filename="../core/resources.py" />
      <source>{} needs about {:.1f} GiB of memory, but only {:.1f} GiB is available. Decimate the mesh first, clip it to a smaller extent, or close other programs.</source>
      <translation>{} potrebuje asi {:.1f} GiB pamäte, ale k dispozícii je len {:.1f} GiB. Najprv sieť decimujte, orežte ju na menší rozsah alebo zatvorte iné programy.</translation>
    </message>
    <message>
      <location filename="../core/strip.py" />
      <source>The angle across a strip needs a 2.5D terrain (one face above each position)</source>
      <translation>Uhol cez pás vyžaduje 2.5D terén (nad každou polohou jeden trojuholník)</translation>
    </message>
    <message>
      <location filename="../core/tin_cleaning.py" />
      <source>Peeled {:,} slivers and long triangles off the data's edge (plan circumradius over {:g} local point spacings, {:.3g} at the median spacing)</source>
      <translation>Z okraja údajov sa odlúpilo {:,} úzkych a dlhých trojuholníkov (polomer opísanej kružnice v pôdoryse nad {:g}-násobkom miestnej vzdialenosti bodov, {:.3g} pri mediáne vzdialenosti)</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>Triangulated on two cores (the western part of the points in a second Python process)</source>
      <translation>Triangulované na dvoch jadrách (západná časť bodov v druhom procese Pythonu)</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>{:,} points; {:,} duplicate XY points merged</source>
      <translation>{:,} bodov; zlúčených duplicitných bodov XY: {:,}</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>TIN: {:,} vertices, {:,} faces</source>
      <translation>TIN: {:,} vrcholov, {:,} trojuholníkov</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>Removed {:,} faces with an edge over the maximum length</source>
      <translation>Odstránených trojuholníkov s hranou dlhšou ako maximálna dĺžka: {:,}</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>Dropped {:,} vertices left without a face</source>
      <translation>Vypustených vrcholov, ktoré zostali bez trojuholníka: {:,}</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>Unknown duplicate rule '{}': use one of {}</source>
      <translation>Neznáme pravidlo pre duplicity '{}': použite jedno z pravidiel {}</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>Triangulated in one process: the split over two cores failed ({})</source>
      <translation>Triangulované v jednom procese: rozdelenie na dve jadrá zlyhalo ({})</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>Points must be an (n, 3) array of X, Y, Z, not of shape {}</source>
      <translation>Body musia byť pole (n, 3) súradníc X, Y, Z, nie tvaru {}</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>{:,} points have NaN or infinite coordinates</source>
      <translation>{:,} bodov má súradnice NaN alebo nekonečné</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>The maximum edge length must be 0 (off) or positive, not {}</source>
      <translation>Maximálna dĺžka hrany musí byť 0 (vypnuté) alebo kladná, nie {}</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>A TIN needs at least 3 points at distinct XY positions; there are {}</source>
      <translation>TIN potrebuje aspoň 3 body s rôznymi polohami XY; je ich {}</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>All {:,} points lie on one line in XY: they form no triangle</source>
      <translation>Všetky body ({:,}) ležia v XY na jednej priamke: netvoria žiadny trojuholník</translation>
    </message>
    <message>
      <location filename="../core/triangulate.py" />
      <source>Every triangle has an edge longer than {:g}: raise the maximum edge length</source>
      <translation>Každý trojuholník má hranu dlhšiu ako {:g}: zvýšte maximálnu dĺžku hrany</translation>
    </message>
    <message>
      <location filename="../core/workers/interpreter.py" />
      <source>No Python {} interpreter was found beside QGIS's Python (prefix {}; tried {}): set the path of one in {}.</source>
      <translation>Vedľa Pythonu QGIS sa nenašiel interpret Python {} (prefix {}; vyskúšané {}): nastavte cestu k nemu v {}.</translation>
    </message>
    <message>
      <location filename="../core/workers/interpreter.py" />
      <source>No Python that can run pymeshlab (Python {} to {}) was found beside QGIS's Python {} (tried {}): install python{} (on Debian and Ubuntu: apt install python{}), or set the path of a Python with pymeshlab in {}.</source>
      <translation>Python, ktorý dokáže spustiť pymeshlab (Python {} až {}), sa nenašiel vedľa Pythonu QGIS {} (vyskúšané {}): nainštalujte python{} (v Debiane a Ubuntu: apt install python{}) alebo nastavte cestu k Pythonu s pymeshlab v {}.</translation>
    </message>
    <message>
      <location filename="../gui/install_dependencies.py" />
      <source>Installing the Python packages of TIN Edge Detection…</source>
      <translation>Inštalujú sa balíky Pythonu pre Detekciu hrán v TIN…</translation>
    </message>
    <message>
      <location filename="../gui/install_dependencies.py" />
      <source>Cancel</source>
      <translation>Zrušiť</translation>
    </message>
    <message>
      <location filename="../gui/install_dependencies.py" />
      <source>TIN Edge Detection</source>
      <translation>Detekcia hrán v TIN</translation>
    </message>
    <message>
      <location filename="../gui/install_dependencies.py" />
      <source>needs Python packages that are missing.</source>
      <translation>potrebuje chýbajúce balíky Pythonu.</translation>
    </message>
    <message>
      <location filename="../gui/install_dependencies.py" />
      <source>Install</source>
      <translation>Inštalovať</translation>
    </message>
    <message>
      <location filename="../gui/install_dependencies.py" />
      <source>Installs {} with QGIS's own Python (pip) into {}</source>
      <translation>Nainštaluje {} pomocou vlastného Pythonu QGIS (pip) do {}</translation>
    </message>
    <message>
      <location filename="../gui/install_dependencies.py" />
      <source>The Python packages are installed in {}.</source>
      <translation>Balíky Pythonu sú nainštalované v {}.</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>TIN edge workflow (paper)</source>
      <translation>Postup detekcie hrán v TIN (z článku)</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <location filename="../processing_provider/provider.py" />
      <source>TIN edge detection</source>
      <translation>Detekcia hrán v TIN</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>The paper's workflow in one model: triangulate the ground points of a point cloud, then the edge hierarchy: decimate the TIN into levels (QECD), detect the edges of every level, give each level-1 edge its persistence across the levels and draw the angle histograms of every level. The Edges output holds the edges of all levels with a level field (the TIN is level 0, each step makes the next level) and, on level 1, the persistence. The paper's sequence '1000000, 0.2, 0.2, 0.2, 0.2' fits a TIN of millions of faces; a sample of a few hundred thousand points gives levels 4 and 5 of a few hundred and about a hundred faces, which hold only a few edges: shorten the sequence (for example '1000000, 0.2, 0.2, 0.2') so that the last level keeps several hundred faces. Open it in the graphical modeler to adapt it.</source>
      <translation>Postup z článku v jednom modeli: striangulovať body terénu z mračna bodov, potom hierarchia hrán: decimovať TIN na úrovne (QECD), detegovať hrany každej úrovne, dať každej hrane úrovne 1 jej perzistenciu naprieč úrovňami a vykresliť histogramy uhlov každej úrovne. Výstup Hrany obsahuje hrany všetkých úrovní s poľom úrovne (TIN je úroveň 0, každý krok vytvorí ďalšiu úroveň) a na úrovni 1 perzistenciu. Postupnosť z článku '1000000, 0.2, 0.2, 0.2, 0.2' zodpovedá TIN s miliónmi trojuholníkov; vzorka s niekoľkými stovkami tisíc bodov dá úrovne 4 a 5 s niekoľkými stovkami a asi stovkou trojuholníkov, ktoré majú len zopár hrán: skráťte postupnosť (napríklad '1000000, 0.2, 0.2, 0.2'), aby posledná úroveň ponechala niekoľko stoviek trojuholníkov. Ak ho chcete prispôsobiť, otvorte ho v grafickom modelári.</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>LAS/LAZ point clouds (*.las *.laz *.LAS *.LAZ)</source>
      <translation>Mračná bodov LAS/LAZ (*.las *.laz *.LAS *.LAZ)</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>Point cloud (LAS/LAZ)</source>
      <translation>Mračno bodov (LAS/LAZ)</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>A LAS, LAZ or COPC point cloud; its ground points (class 2) are triangulated.</source>
      <translation>Mračno bodov LAS, LAZ alebo COPC; jeho body terénu (trieda 2) sa striangulujú.</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <location filename="../algorithms/decimate_mesh.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level sequence</source>
      <translation>Postupnosť úrovní</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>Decimation levels: target face counts, or shares (below 1) of the previous level. Fit it to the input's size: the last level should keep several hundred faces (each 0.2 step keeps a fifth).</source>
      <translation>Úrovne decimácie: cieľové počty trojuholníkov alebo podiely (menšie ako 1) predchádzajúcej úrovne. Prispôsobte ju veľkosti vstupu: posledná úroveň by mala mať niekoľko stoviek trojuholníkov (každý krok 0,2 ponechá pätinu).</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Threshold angle (degrees)</source>
      <translation>Prahová hodnota uhla (stupne)</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>Edges whose dihedral angle is above this are detected at every level, and it is marked in the histograms.</source>
      <translation>Na každej úrovni sa detegujú hrany, ktorých uhol medzi normálami je väčší ako táto hodnota; v histogramoch je vyznačená.</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>Triangulate</source>
      <translation>Triangulácia</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>Edge hierarchy</source>
      <translation>Hierarchia hrán</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <location filename="../algorithms/styles.py" />
      <source>Ground TIN</source>
      <translation>TIN terénu</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <source>Level meshes</source>
      <translation>Siete úrovní</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Level summary</source>
      <translation>Súhrn úrovní</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <location filename="../algorithms/detect_edges.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <location filename="../algorithms/tiled_workflow.py" />
      <source>Edges</source>
      <translation>Hrany</translation>
    </message>
    <message>
      <location filename="../processing_provider/model_texts.py" />
      <location filename="../algorithms/edge_hierarchy.py" />
      <source>Histogram report</source>
      <translation>Správa s histogramami</translation>
    </message>
    <message>
      <location filename="../processing_provider/models.py" />
      <source>To adapt it, right-click it in the Processing Toolbox and choose Edit Model…: a copy opens in the modeler and is saved among your own models.</source>
      <translation>Ak ho chcete upraviť, kliknite naň pravým tlačidlom v Nástrojoch na spracovanie a zvoľte Upraviť model…: kópia sa otvorí v modelári a uloží sa medzi vaše vlastné modely.</translation>
    </message>
    <message>
      <location filename="../processing_provider/models.py" />
      <source>Edit Model…</source>
      <translation>Upraviť model…</translation>
    </message>
    <message>
      <location filename="../processing_provider/provider.py" />
      <source>Python interpreter for the worker processes: decimation, second core of the triangulation (empty: the one beside QGIS's Python)</source>
      <translation>Interpreter Pythonu pre pomocné procesy: decimácia, druhé jadro triangulácie (prázdne: ten vedľa Pythonu QGIS)</translation>
    </message>
    <message>
      <location filename="../processing_provider/provider.py" />
      <source>Folder of wheels to install the Python dependencies from, offline (empty: the package index, or the TINEDGES_WHEELHOUSE environment variable)</source>
      <translation>Priečinok so súbormi wheel, z ktorých sa závislosti Pythonu nainštalujú offline (prázdne: index balíkov alebo premenná prostredia TINEDGES_WHEELHOUSE)</translation>
    </message>
  </context>
</TS>
