import sys; import os; sys.path.insert(0,os.path.dirname(os.path.abspath(__file__))); from events import *
def report(path,legs_=('LF','RF'),verbose=False):
    d=get(path); t=d['t']
    tot=sum(d[l+'_grf'] for l in legs)
    dt=t[1]-t[0]
    pr=np.gradient(d['torso_pitch'],dt)
    for leg in legs_:
        ev=liftoffs(d,leg)
        rows=[]
        for i,j,s in ev:
            ph,_=rg_phase(d,leg,i)
            z=d[leg+'_foot_z']; rise=z[i:j+1].max()-z[i-1]
            c=contra[leg]; ip=ipsi[leg]
            rows.append(dict(ph=ph,short=s,sl=d[leg+'_swing_law'][i],rise=rise*1000,tot=tot[i],vz=d['torso_vz'][i],pitch=d['torso_pitch'][i],pr=pr[i],
              cst=d[c+'_stance'][i],cgrf=d[c+'_grf'][i],ist=d[ip+'_stance'][i],igrf=d[ip+'_grf'][i],
              pre=d[leg+'_grf'][max(0,i-6)],dur=(t[j]-t[i])*1000,t=t[i]))
        bins=[(0,0.3),(0.3,0.588),(0.588,0.85),(0.85,1.01)]
        for b in bins:
            for s in (True,False):
                R=[r for r in rows if b[0]<=r['ph']<b[1] and r['short']==s]
                if not R: continue
                m=lambda k: np.mean([r[k] for r in R])
                print('%s ph[%.2f,%.2f) %s n=%3d swinglaw %.2f rise %.2fmm dur %3.0fms totGRF %.1f vz %+.3f pitch %+.3f prate %+.2f | contra st %.2f grf %.1f | ipsi st %.2f grf %.1f | own grf 30ms before %.1f'%(
                    leg,b[0],b[1],'short' if s else 'long ',len(R),m('sl'),m('rise'),m('dur'),m('tot'),m('vz'),m('pitch'),m('pr'),m('cst'),m('cgrf'),m('ist'),m('igrf'),m('pre')))
                if verbose: print('    t:',' '.join('%.3f'%r['t'] for r in R[:12]))
if __name__=='__main__':
    report(sys.argv[1],tuple(sys.argv[2].split(',')) if len(sys.argv)>2 else ('LF','RF'),verbose=True)
