// The interface in Polish, third part: File > Export animation's dialog, its refusals and its
// outcome (app/state/animation_export.hpp, app/panel/panel_export.cpp).
#include "app/state/messages_pl.hpp"

namespace eggshade {

const std::vector<Translation>& polishExportWords() {
  static const std::vector<Translation> table = {
      {"Export animation...", "Eksportuj animację..."},
      {"export an animation: a GIF or APNG of the camera orbiting, the lights sweeping or N growing",
       "eksport animacji: GIF lub APNG z kamerą krążącą wokół jajka, światłami w ruchu albo rosnącym N"},
      {"Export animation", "Eksport animacji"},
      {"Export the animation to", "Eksportuj animację do"},
      {"no folders or animation files here", "brak tu folderów i plików animacji"},
      {"animation", "animacja"},
      {"turntable: the camera orbits once", "obrót: kamera okrąża jajko raz"},
      {"lights: the lights sweep 45 degrees each way",
       "światła: światła wychylają się o 45 stopni w obie strony"},
      {"subdivisions: N goes 4-64 and back", "podziały: N rośnie od 4 do 64 i wraca"},
      {"frames", "klatki"},
      {"frames per second", "klatki na sekundę"},
      {"width", "szerokość"},
      {"height", "wysokość"},
      {"layout (as on screen):", "układ (jak na ekranie):"},
      {"no file chosen yet", "nie wybrano jeszcze pliku"},
      {"Choose file...", "Wybierz plik..."},
      {"frame %d of %d", "klatka %d z %d"},
      {"Export", "Eksportuj"},
      {"Close", "Zamknij"},
      {"animation saved:", "animacja zapisana:"},
      // The refusals: the field, the value, the range.
      {"file: choose where to save the animation (.gif or .png)",
       "plik: wybierz, gdzie zapisać animację (.gif lub .png)"},
      {": the extension decides the format: .gif (GIF) or .png (APNG, lossless)",
       ": format wynika z rozszerzenia: .gif (GIF) lub .png (APNG, bezstratny)"},
      {": a file name needs a name before its extension",
       ": nazwa pliku potrzebuje nazwy przed rozszerzeniem"},
      {"frames: %d is outside %d-%d (the frames of one loop)",
       "klatki: %d jest poza zakresem %d-%d (klatki jednej pętli)"},
      {"frames per second: %d is outside %d-%d", "klatki na sekundę: %d jest poza zakresem %d-%d"},
      {"width: %d is outside %d-%d pixels", "szerokość: %d jest poza zakresem %d-%d pikseli"},
      {"height: %d is outside %d-%d pixels", "wysokość: %d jest poza zakresem %d-%d pikseli"},
      // The page's (no file browser there: a download).
      {"download's name", "nazwa pobieranego pliku"},
      {"The animation is downloaded under this name, as an animated PNG (.png, lossless); GIF files are "
       "the desktop eggshade's.",
       "Animacja zostanie pobrana pod tą nazwą jako animowany PNG (.png, bezstratnie); pliki GIF "
       "zapisuje eggshade na komputerze."},
      {": the page writes animated PNG files (.png); GIF files are the desktop eggshade's",
       ": strona zapisuje animowane pliki PNG (.png); pliki GIF zapisuje eggshade na komputerze"},
  };
  return table;
}

}  // namespace eggshade
