/**
 * GPU textures from the yarn map set (§5.1 of the fuzzy-yarn paper: "the properties of each
 * yarn material are expressed through corresponding maps"). The RgbaImage buffers are wrapped,
 * not copied. u runs along the yarn and repeats; v runs across the texture width H and is
 * clamped, so the fuzz edge never wraps onto the opposite edge.
 */
import {
  ClampToEdgeWrapping,
  DataTexture,
  LinearFilter,
  LinearMipmapLinearFilter,
  NoColorSpace,
  RepeatWrapping,
  RGBAFormat,
  SRGBColorSpace,
  UnsignedByteType,
} from 'three';
import type { RgbaImage, YarnAppearance, YarnMaps } from '../yarn/appearance';

export type MapName = keyof YarnMaps;

export interface YarnTextures {
  albedo: DataTexture;
  opacity: DataTexture;
  roughness: DataTexture;
  metalness: DataTexture;
  normal: DataTexture;
  ao: DataTexture;
}

export interface TextureOptions {
  /** anisotropic filtering level; yarns are seen at grazing angles in side and iso views. */
  anisotropy: number;
}

export const TEXTURE_DEFAULTS: TextureOptions = { anisotropy: 8 };

/** One DataTexture over an RgbaImage's own buffer. Only the albedo is colour (sRGB) data. */
export function textureFromImage(image: RgbaImage, color: boolean, options: TextureOptions = TEXTURE_DEFAULTS): DataTexture {
  const bytes = new Uint8Array(image.data.buffer, image.data.byteOffset, image.data.byteLength);
  const tex = new DataTexture(bytes, image.width, image.height, RGBAFormat, UnsignedByteType);
  tex.colorSpace = color ? SRGBColorSpace : NoColorSpace;
  tex.wrapS = RepeatWrapping;
  tex.wrapT = ClampToEdgeWrapping;
  tex.magFilter = LinearFilter;
  tex.minFilter = LinearMipmapLinearFilter;
  tex.generateMipmaps = true;
  tex.anisotropy = options.anisotropy;
  tex.flipY = false;
  tex.needsUpdate = true;
  return tex;
}

export function createYarnTextures(appearance: YarnAppearance, options: TextureOptions = TEXTURE_DEFAULTS): YarnTextures {
  const m = appearance.maps;
  const tex = (name: MapName, color = false) => {
    const t = textureFromImage(m[name], color, options);
    t.name = `${appearance.id}:${name}`;
    return t;
  };
  return {
    albedo: tex('albedo', true),
    opacity: tex('opacity'),
    roughness: tex('roughness'),
    metalness: tex('metalness'),
    normal: tex('normal'),
    ao: tex('ao'),
  };
}

export function disposeYarnTextures(t: YarnTextures): void {
  for (const tex of Object.values(t) as DataTexture[]) tex.dispose();
}

/**
 * Textures are the expensive part of a rebuild (upload + mipmaps), and they depend only on the
 * appearance, so they are kept per appearance id across rebuilds.
 */
export class TextureCache {
  private readonly byId = new Map<string, YarnTextures>();

  constructor(private readonly options: TextureOptions = TEXTURE_DEFAULTS) {}

  get(appearance: YarnAppearance): YarnTextures {
    let t = this.byId.get(appearance.id);
    if (!t) {
      t = createYarnTextures(appearance, this.options);
      this.byId.set(appearance.id, t);
    }
    return t;
  }

  /** Disposes the textures of every appearance not in `ids` (a retired photo's, say). */
  retain(ids: ReadonlySet<string>): void {
    for (const [id, t] of this.byId) {
      if (ids.has(id)) continue;
      disposeYarnTextures(t);
      this.byId.delete(id);
    }
  }

  dispose(): void {
    for (const t of this.byId.values()) disposeYarnTextures(t);
    this.byId.clear();
  }
}
