import java.io.*;
import java.nio.charset.StandardCharsets;
import java.util.*;

// Prints java.util.HashMap iteration order, to cross-check src/adl/javaorder.ts.
// Reads stdin; key sets are separated by blank lines, answers likewise.
//   java HashOrder          each line a key, in insertion order -> the keys in iteration order
//   java HashOrder --hash   each line a key -> "key<TAB>hashCode"
//   java HashOrder --sheet  each line "ANIM_NAME frameCount", in propTable order -> the engine's
//                           frame draw order (animations map, then the transforms map)
public class HashOrder {
  public static void main(String[] args) throws IOException {
    String mode = args.length > 0 ? args[0] : "";
    BufferedReader in = new BufferedReader(new InputStreamReader(System.in, StandardCharsets.UTF_8));
    List<List<String>> sets = new ArrayList<>();
    List<String> cur = new ArrayList<>();
    for (String line; (line = in.readLine()) != null; ) {
      if (line.isEmpty()) { sets.add(cur); cur = new ArrayList<>(); } else cur.add(line);
    }
    sets.add(cur);
    StringBuilder out = new StringBuilder();
    for (int s = 0; s < sets.size(); s++) {
      if (s > 0) out.append('\n');
      for (String line : answer(mode, sets.get(s))) out.append(line).append('\n');
    }
    System.out.print(out);
  }

  static List<String> answer(String mode, List<String> lines) {
    List<String> res = new ArrayList<>();
    if (mode.equals("--hash")) {
      for (String k : lines) res.add(k + "\t" + k.hashCode());
    } else if (mode.equals("--sheet")) {
      HashMap<String, Integer> animations = new HashMap<>();
      for (String l : lines) {
        String[] p = l.split(" ");
        animations.put(p[0], Integer.parseInt(p[1]));
      }
      HashMap<String, Integer> transforms = new HashMap<>();
      for (Map.Entry<String, Integer> e : animations.entrySet()) {
        for (int n = 1; n <= e.getValue(); n++) transforms.put(e.getKey() + "_" + n, n);
      }
      res.addAll(transforms.keySet());
    } else {
      HashMap<String, Integer> m = new HashMap<>();
      for (int i = 0; i < lines.size(); i++) m.put(lines.get(i), i);
      res.addAll(m.keySet());
    }
    return res;
  }
}
